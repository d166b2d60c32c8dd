#include "ClaimFiles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "DataInput.h"
#include "Errors.h"
#include "FitJson.h"
#include "JsonReader.h"
#include "Laws.h"
#include "Statistics.h"

namespace tapsim {

namespace {

std::vector<std::string> splitTabs(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream in(line);
    for (std::string c; std::getline(in, c, '\t');) cells.push_back(c);
    return cells;
}

double numberOrNaN(const std::string& cell) {
    try {
        std::size_t used = 0;
        const double v = std::stod(cell, &used);
        return used == cell.size() ? v : NAN;
    } catch (const std::exception&) {
        return NAN;  // (text, NaN, "—")
    }
}

std::ifstream openInput(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot be read (is the figure stage done?)");
    return in;
}

// The value of a fitted or measured parameter with its error: the
// bootstrap's where the fit has one, else the covariance's.
Estimate parameter(const nlohmann::json& fit, const std::string& name, const std::string& path) {
    const auto& p = parameterOf(fit, name, path);
    const double boot = fitParameter(p, "bootstrap_error", path + ": " + name);
    return {fitParameter(p, "value", path + ": " + name),
            std::isfinite(boot) ? boot : fitParameter(p, "error", path + ": " + name)};
}
double chi2PerDof(const nlohmann::json& fit) { return fit.contains("chi2_per_dof") && fit["chi2_per_dof"].is_number() ? fit["chi2_per_dof"].get<double>() : NAN; }

SceneResult sceneResult(const ClaimFiles& files, const ClaimFiles::Scene& s) {
    SceneResult r;
    r.name = s.name;
    r.grains = s.name.substr(0, s.name.find('-'));
    r.xi = s.xi;
    r.disks = s.disks;
    const std::string base = files.fits + "/" + s.name;
    const auto ml = readFitResult(base + ".ml.json");
    if (ml["model"] != "mittag-leffler") throw InputError(base + ".ml.json: not a Mittag-Leffler fit");
    r.runs = ml["runs"].get<int>();
    r.converged = ml["converged"].get<bool>();
    // rho_0 is measured even where the fit fails
    r.rho0 = parameter(ml, "rho_0", base + ".ml.json");
    if (r.converged) {
        r.rhoInf = parameter(ml, "rho_inf", base + ".ml.json");
        r.tau = parameter(ml, "tau", base + ".ml.json");
        r.alpha = parameter(ml, "alpha", base + ".ml.json");
        r.chi2PerDof = chi2PerDof(ml);
    }
    const auto se = readFitResult(base + ".se.json");
    if (se["model"] != "stretched") throw InputError(base + ".se.json: not a stretched-exponential fit");
    r.stretchedConverged = se["converged"].get<bool>();
    if (r.stretchedConverged) {
        r.stretchedTau = parameter(se, "tau", base + ".se.json");
        r.beta = parameter(se, "beta", base + ".se.json");
        r.stretchedChi2PerDof = chi2PerDof(se);
    }
    const auto points = readTsvPoints(base + ".runs.tsv", {"tap", "rho", std::string("run"), std::nullopt});
    std::map<std::string, std::vector<Sample>> runs;
    for (const auto& p : points) {
        runs[p.run].push_back({static_cast<int>(p.x), p.y});
        r.taps = std::max(r.taps, static_cast<int>(p.x));
    }
    std::vector<std::vector<Sample>> series;
    for (auto& [run, samples] : runs) series.push_back(std::move(samples));
    const Estimate last = steadyLevel(points);  // (the rho_inf that --rho-inf steady holds)
    r.lastFifth = {last.value, last.error};
    try {
        r.plateau = plateauOf(series, r.taps);
        r.hasPlateau = true;
    } catch (const std::invalid_argument&) {
        r.hasPlateau = false;  // (no rise, or too few taps: the table says so)
    }
    return r;
}

// Eq. 13's fit and Eq. 18's, where 0.8 <= rho~ <= 0.98 (rho~ with the fit's measured rho_0).
MobilityResult mobilityResult(const ClaimFiles& files, const SceneResult& scene) {
    MobilityResult m;
    m.scene = scene.name;
    const std::string base = files.fits + "/" + scene.name;
    const auto mu = readFitResult(base + ".mu.json");
    m.converged = mu["converged"].get<bool>();
    if (m.converged) {
        m.k = parameter(mu, "k", base + ".mu.json");
        m.chi2PerDof = chi2PerDof(mu);
    }
    if (!scene.converged) return m;
    m.rhoTildeFrom = 0.8;
    m.rhoTildeTo = 0.98;
    std::map<double, double> rhoTilde;
    for (const auto& p : readTsvPoints(base + ".mean.tsv", {"tap", "rho", std::nullopt, std::nullopt}))
        rhoTilde[p.x] = (p.y - scene.rho0.value) / (scene.rhoInf.value - scene.rho0.value);
    // (the standard error is 0 where there is one run: such taps have no weight and are left out)
    const Block mean = readTable(base + ".mu.mean.tsv");
    const auto &tap = mean.column("tap"), &value = mean.column("mobility"), &sem = mean.column("mobility_sem");
    std::vector<DataPoint> points;
    for (std::size_t i = 0; i < tap.size(); ++i) {
        const auto it = rhoTilde.find(tap[i]);
        if (tap[i] >= kTransientFrom && it != rhoTilde.end() && it->second >= m.rhoTildeFrom && it->second <= m.rhoTildeTo &&
            value[i] > 0 && sem[i] > 0)
            points.push_back({"", it->second, value[i], sem[i]});
    }
    m.eq18Points = static_cast<int>(points.size());
    if (points.size() < 4) return m;
    FitOptions o;
    o.bootstrapReplicas = 0;
    const FitReport r = fitLaw("mobility-density", points, o);
    m.eq18Converged = r.converged;
    if (r.converged) m.m = {r.parameter("m").value, r.parameter("m").error};
    return m;
}

}  // namespace

std::map<std::string, Block> readBlocks(const std::string& path, const std::string& single) {
    auto in = openInput(path);
    std::map<std::string, Block> blocks;
    Block* b = nullptr;
    std::vector<std::string> header;
    int lineNo = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNo;
        if (line.rfind("# ", 0) == 0) {
            b = &blocks[line.substr(2)];
            b->name = path + ", block " + line.substr(2);
            header.clear();
            continue;
        }
        if (line.empty()) {
            continue;
        }
        if (!b) {
            b = &blocks[single];
            b->name = path;
        }
        auto cells = splitTabs(line);
        if (header.empty()) {
            header = cells;
            for (const auto& h : header) {
                b->columns[h];
                b->texts[h];
            }
            continue;
        }
        if (cells.size() != header.size())
            throw InputError(path + ", line " + std::to_string(lineNo) + ": " + std::to_string(cells.size()) +
                             " cells, its header has " + std::to_string(header.size()));
        for (std::size_t k = 0; k < cells.size(); ++k) {
            b->columns[header[k]].push_back(numberOrNaN(cells[k]));
            b->texts[header[k]].push_back(cells[k]);
        }
    }
    return blocks;
}

Block readTable(const std::string& path) {
    auto blocks = readBlocks(path, path);
    const auto it = blocks.find(path);
    if (blocks.size() != 1 || it == blocks.end())
        throw InputError(path + ": expected one table under a header line, without \"# \" headings");
    return std::move(it->second);
}

// Per run, the share of the arches that survived a tap and their mean
// overlap, pooled over its taps; then their means over runs.
ArchLives archLives(const std::string& file) {
    const Block b = readTable(file);
    const auto &run = b.column("run"), &arches = b.column("arches"), &survived = b.column("survived"),
               &overlap = b.column("overlap_sum"), &xi = b.column("xi_percent");
    if (xi.empty()) throw InputError(file + ": no rows");
    for (double x : xi)
        if (x != xi.front()) throw InputError(file + ": column xi_percent: more than one intensity (" + formatNumber(x) + ")");
    std::map<double, std::array<double, 3>> byRun;  // run -> arches, survived, overlap
    for (std::size_t i = 0; i < run.size(); ++i) {
        auto& r = byRun[run[i]];
        r[0] += arches[i];
        r[1] += survived[i];
        r[2] += overlap[i];
    }
    std::vector<double> share, mean;
    for (const auto& [r, sums] : byRun)
        if (sums[0] > 0) share.push_back(sums[1] / sums[0]), mean.push_back(sums[2] / sums[0]);
    if (share.empty()) throw InputError(file + ": no arch at any of its taps");
    return {xi.front(), static_cast<int>(share.size()), meanWithError(share), meanWithError(mean)};
}

ClaimInputs readClaimInputs(const ClaimFiles& files) {
    ClaimInputs in;
    for (const auto& s : files.scenes) in.scenes.push_back(sceneResult(files, s));
    for (const std::string g : {"A", "B"}) {
        const auto j = readFitResult(files.power + "/" + g + ".power.json");
        PowerResult p;
        p.converged = j["converged"].get<bool>();
        if (p.converged) {
            p.K = parameter(j, "K", files.power + "/" + g + ".power.json");
            p.gamma = parameter(j, "gamma", files.power + "/" + g + ".power.json");
            p.chi2PerDof = chi2PerDof(j);
        }
        in.power[g] = p;
    }
    for (const auto& name : files.mobility) {
        const auto s = std::find_if(in.scenes.begin(), in.scenes.end(), [&](const SceneResult& r) { return r.name == name; });
        if (s == in.scenes.end()) throw InputError("option --mobility " + name + ": not one of the --scene names");
        in.mobility.push_back(mobilityResult(files, *s));
    }
    for (const auto& [file, single] : std::vector<std::pair<std::string, std::string>>{
             {"fig4.tsv", ""}, {"fig5.tsv", "fig5"}, {"fig7.tsv", ""}, {"fig8.tsv", ""}, {"fig9.tsv", ""},
             {"fig10.tsv", "fig10"}, {"fig11.tsv", ""}})
        for (auto& [name, block] : readBlocks(files.figures + "/" + file, single)) in.blocks[name] = std::move(block);
    for (auto& [name, block] : readBlocks(files.a2, "A2/connectivity.tsv")) in.blocks[name] = std::move(block);
    const Block stopping = readTable(files.figures + "/stopping.tsv");
    const auto& scene = stopping.text("scene");
    for (std::size_t i = 0; i < scene.size(); ++i)
        in.stopping.push_back({scene[i], stopping.column("stopped outright per tap")[i]});
    for (const auto& file : files.arches) in.arches.push_back(archLives(file));
    std::sort(in.arches.begin(), in.arches.end(), [](const ArchLives& x, const ArchLives& y) { return x.xi < y.xi; });
    if (!files.budget.empty()) {
        const Block b = readTable(files.budget);
        const auto &number = b.text("number"), &choice = b.text("choice (default)"), &kind = b.text("kind");
        for (std::size_t i = 0; i < number.size(); ++i)
            in.budget.push_back({number[i], choice[i], kind[i], b.column("shift")[i], b.column("shift_error")[i],
                                 b.column("own_error")[i]});
    }
    return in;
}

}  // namespace tapsim
