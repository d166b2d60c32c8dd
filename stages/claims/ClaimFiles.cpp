#include "ClaimFiles.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "DataInput.h"
#include "Errors.h"
#include "FitJson.h"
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

// A table as text rows under its header.
struct TextTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::size_t column(const std::string& name, const std::string& path) const {
        for (std::size_t k = 0; k < header.size(); ++k)
            if (header[k] == name) return k;
        throw InputError(path + ": has no column \"" + name + "\"");
    }
};
TextTable readTable(const std::string& path) {
    auto in = openInput(path);
    TextTable t;
    int lineNo = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNo;
        if (line.empty() || line[0] == '#') continue;
        auto cells = splitTabs(line);
        if (t.header.empty()) {
            t.header = cells;
        } else {
            if (cells.size() != t.header.size())
                throw InputError(path + ", line " + std::to_string(lineNo) + ": " + std::to_string(cells.size()) +
                                 " cells, the header has " + std::to_string(t.header.size()));
            t.rows.push_back(std::move(cells));
        }
    }
    return t;
}

// The value of a fitted or measured parameter with its error: the
// bootstrap's where the fit has one, else the covariance's.
Measured parameter(const nlohmann::json& fit, const std::string& name, const std::string& path) {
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
    std::map<std::string, std::vector<Sample>> runs;
    for (const auto& p : readTsvPoints(base + ".runs.tsv", {"tap", "rho", std::string("run"), std::nullopt})) {
        runs[p.run].push_back({static_cast<int>(p.x), p.y});
        r.taps = std::max(r.taps, static_cast<int>(p.x));
    }
    const TapWindow w = steadyState(r.taps);
    std::vector<double> means;
    std::vector<std::vector<Sample>> series;
    for (auto& [run, samples] : runs) {
        double sum = 0;
        int n = 0;
        for (const auto& x : samples)
            if (x.tap >= w.first && x.tap <= w.last) {
                sum += x.value;
                ++n;
            }
        if (n) means.push_back(sum / n);
        series.push_back(std::move(samples));
    }
    const Estimate last = meanWithError(means);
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
    const auto series = readBlocks(base + ".mu.mean.tsv", "mu");
    const Block& mean = series.at("mu");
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
            for (const auto& h : header) b->columns[h];
            continue;
        }
        if (cells.size() != header.size())
            throw InputError(path + ", line " + std::to_string(lineNo) + ": " + std::to_string(cells.size()) +
                             " cells, its header has " + std::to_string(header.size()));
        b->labels.push_back(cells[0]);
        for (std::size_t k = 0; k < cells.size(); ++k) b->columns[header[k]].push_back(numberOrNaN(cells[k]));
    }
    return blocks;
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
    const std::string stopping = files.figures + "/stopping.tsv";
    const TextTable st = readTable(stopping);
    const auto scene = st.column("scene", stopping), outright = st.column("stopped outright per tap", stopping);
    for (const auto& row : st.rows) in.stopping.push_back({row[scene], numberOrNaN(row[outright])});
    if (!files.budget.empty()) {
        const TextTable b = readTable(files.budget);
        const auto number = b.column("number", files.budget), choice = b.column("choice (default)", files.budget),
                   kind = b.column("kind", files.budget), shift = b.column("shift", files.budget),
                   error = b.column("shift_error", files.budget), own = b.column("own_error", files.budget);
        for (const auto& row : b.rows)
            in.budget.push_back({row[number], row[choice], row[kind], numberOrNaN(row[shift]), numberOrNaN(row[error]),
                                 numberOrNaN(row[own])});
    }
    return in;
}

}  // namespace tapsim
