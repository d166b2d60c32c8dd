#include "Report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "AnalysisStore.h"
#include "AtomicFile.h"
#include "Drift.h"
#include "Errors.h"
#include "FitJson.h"
#include "Laws.h"
#include "ModelVersion.h"
#include "RunFile.h"
#include "RunName.h"
#include "RunTables.h"

namespace tapsim {

namespace {

struct RunCost {
    double cpuSeconds = 0;
    int taps = 0;
    std::string model;
    std::string simulation;  // what determines its results (simulationKey)
    int runIndex = 0;
};

// CPU seconds and taps of one complete run file (its timings table), and
// what it is a run of.
RunCost runCost(const std::string& path) {
    const RunFile file(path);  // checks it is a run file (or an archive entry, which has no state)
    const auto timings = readRunTimings(path);
    if (timings.lastTap != file.scene().taps)
        throw InputError(path + ": holds taps up to " + std::to_string(timings.lastTap) + " of its scene's " +
                         std::to_string(file.scene().taps) + "; finish it (tap " + path + ")");
    return {timings.cpuSeconds, timings.lastTap, file.modelVersion(), simulationKey(file.scene()), file.runIndex()};
}

// rho(t) of one run file (its analysis_rho table).
std::vector<Sample> rhoSeries(const std::string& path) {
    std::vector<Sample> out;
    for (const auto& [tap, rho] : readRhoSeries(path)) out.push_back({tap, rho});
    return out;
}

// The drift of a scene's rho over its last fifth, per 100 taps, and the note
// its fitted numbers carry when it is not consistent with zero.
struct SceneDrift {
    std::string cell, note;
};
SceneDrift sceneDrift(const std::vector<std::string>& runs, int taps) {
    const auto window = steadyState(taps);
    if (window.last - window.first + 1 < 3) return {"— (fewer than 3 taps in the last fifth)", ""};
    std::vector<std::vector<Sample>> series;
    for (const auto& r : runs) series.push_back(rhoSeries(r));
    Drift d;
    try {
        d = driftOver(series, window);
    } catch (const std::invalid_argument& e) {  // a run without rho(t) at some taps of the window
        throw InputError("the runs " + runs.front() + " ...: " + e.what());
    }
    char buf[160];
    if (std::isnan(d.error))
        std::snprintf(buf, sizeof buf, "%.2g (one run: no error)", 100 * d.slope);
    else
        std::snprintf(buf, sizeof buf, "%.2g ± %.2g", 100 * d.slope, 100 * d.error);
    SceneDrift out{buf, ""};
    if (d.significant()) {
        std::snprintf(buf, sizeof buf,
                      "still compacting over taps %d-%d (drift %s per 100 taps): its numbers describe rho(t) up to "
                      "tap %d, not a steady state",
                      window.first, window.last, out.cell.c_str(), window.last);
        out.note = buf;
    }
    return out;
}

std::string valueWithError(const nlohmann::json& p, const std::string& what) {
    char buf[128];
    const double v = fitParameter(p, "value", what);
    if (p.value("fixed", false) && !p.value("measured", false)) {
        std::snprintf(buf, sizeof buf, "%.4g (fixed)", v);
        return buf;
    }
    std::snprintf(buf, sizeof buf, "%.5g ± %.2g", v, fitParameter(p, "error", what));
    std::string s = buf;
    if (p.value("measured", false)) s += " (measured)";
    if (p.contains("bootstrap_error")) {
        std::snprintf(buf, sizeof buf, " (bootstrap ± %.2g)", fitParameter(p, "bootstrap_error", what));
        s += buf;
    }
    return s;
}

std::string chi2PerDof(const nlohmann::json& fit) {
    char chi[32];
    const double x = fit.contains("chi2_per_dof") && fit["chi2_per_dof"].is_number() ? fit["chi2_per_dof"].get<double>()
                                                                                     : std::nan("");
    std::snprintf(chi, sizeof chi, "%.3g", x);
    return chi;
}
// Each run's cost, checked: the runs of one scene are runs of one simulation,
// each run index once. `models` lists the model versions of all, as the
// page's header names them.
std::map<std::string, RunCost> runCosts(const std::vector<SceneRuns>& scenes, std::string& models) {
    std::map<std::string, RunCost> costs;  // by run file
    for (const auto& s : scenes) {
        std::map<int, std::string> byIndex;  // (the runs of one scene: one simulation, each index once)
        for (const auto& r : s.runs) {
            const auto& c = costs[r] = runCost(r);
            if (models.find("`" + c.model + "`") == std::string::npos)
                models += (models.empty() ? "`" : ", `") + c.model + "`";
            if (c.simulation != costs[s.runs.front()].simulation)
                throw InputError("option --scene " + s.name + ": " + r +
                                 " is a run of another scene or model version than " + s.runs.front() +
                                 " (runinfo shows each one's)");
            if (const auto [it, fresh] = byIndex.emplace(c.runIndex, r); !fresh)
                throw InputError("option --scene " + s.name + ": " + r + " and " + it->second + " are both its run " +
                                 std::to_string(c.runIndex));
        }
    }
    return costs;
}

void writeHeader(std::ostream& md, const ReportContent& c, const std::string& models) {
    md << "# " << c.title << "\n\n"
       << "Generated by `make` at scale `" << c.scale << "` from the fit results and run files; "
       << (models.empty() ? std::string("no runs given (option --scene)")
                          : "runs of model version " + models + " (engine/ModelVersion.h)")
       << ", analysis version `" << kAnalysisVersion
       << "`. Every number below is read from the results, none is typed.\n\n";
    md << "## Fitted quantities and what they cost\n\n"
       << "Mittag-Leffler law (Eq. 6) fitted to the mean rho(t) over runs for t >= " << kTransientFrom
       << ", weighted by the standard error of the mean, with rho_0 held at its measured value, the mean over "
          "runs at t = 0 (as the study defines it: its error is the standard error over runs, and it is "
          "measured again in each bootstrap replica); errors from the covariance scaled by chi^2/dof (which "
          "hold rho_0 fixed), and from a bootstrap over runs where there are several.\n\n"
       << "Drift: the slope of rho(t) over the scene's last fifth of taps, per 100 taps, fitted to each run "
          "and averaged over runs (error: the standard error over runs; fit/Drift.h); where it differs from "
          "zero by more than two errors the note says so.\n\n"
       << "| scene | runs | taps | CPU s | rho_inf | rho_0 | tau (taps) | alpha | chi^2/dof | drift | note |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|\n";
}

// The cells of a scene's row after its CPU time: its Mittag-Leffler fit (at
// `path`) and its drift.
void writeFitCells(std::ostream& md, const nlohmann::json& j, const std::string& path, const SceneDrift& drift) {
    if (!j["converged"].get<bool>()) {
        md << "— | — | — | — | — | " << drift.cell << " | not fitted: " << j["message"].get<std::string>()
           << (drift.note.empty() ? "" : "; " + drift.note) << " |\n";
        return;
    }
    if (j["model"] != "mittag-leffler")
        throw InputError(path + ": expected a mittag-leffler fit, got model " + j["model"].dump());
    auto param = [&](const char* name) {
        return valueWithError(parameterOf(j, name, path), path + ": parameter " + name);
    };
    md << param("rho_inf") << " | " << param("rho_0") << " | " << param("tau") << " | " << param("alpha") << " | "
       << chi2PerDof(j) << " | " << drift.cell << " | ";
    std::string notes;
    for (const auto& n : j.value("notes", nlohmann::json::array()))
        notes += (notes.empty() ? "" : "; ") + n.get<std::string>();
    if (!drift.note.empty()) notes += (notes.empty() ? "" : "; ") + drift.note;
    md << notes << " |\n";
}

// The table of the fitted quantities, a row per scene, and the CPU time of
// all runs; returns the notes of the scenes still compacting, by scene.
std::map<std::string, std::string> writeFittedQuantities(std::ostream& md, const ReportContent& c,
                                                         std::map<std::string, RunCost>& costs) {
    double total = 0;
    std::map<std::string, std::string> drifting;  // scene -> its note, for the scenes still compacting
    for (const auto& s : c.scenes) {
        double cpu = 0;
        int taps = 0;
        for (const auto& r : s.runs) {
            cpu += costs[r].cpuSeconds;
            taps = costs[r].taps;
        }
        total += cpu;
        const auto path = c.fits / (s.name + ".ml.json");
        const auto j = readFitResult(path.string());
        if (const auto fitted = j["runs"].get<std::size_t>(); fitted > 0 && fitted != s.runs.size())
            throw InputError(path.string() + ": fitted to " + std::to_string(fitted) + " runs, but --scene " + s.name +
                             " gives " + std::to_string(s.runs.size()) + " run files");
        const auto drift = sceneDrift(s.runs, taps);
        if (!drift.note.empty()) drifting[s.name] = drift.note;
        md << "| " << s.name << " | " << s.runs.size() << " | " << taps << " | " << std::lround(cpu) << " | ";
        writeFitCells(md, j, path.string(), drift);
    }
    md << "\nCPU time of all these runs: " << std::lround(total) << " s.\n\n";
    return drifting;
}

// The note of an --extra fit (FIT.json=SCENE,...): the scenes it is fitted
// from that are still compacting, each of them a scene of the page.
std::string extraNote(const std::string& arg, const std::vector<SceneRuns>& scenes,
                      const std::map<std::string, std::string>& drifting) {
    const auto eq = arg.find('=');
    std::string still;
    for (std::string rest = eq == std::string::npos ? "" : arg.substr(eq + 1); !rest.empty();) {
        const auto comma = rest.find(',');
        const std::string scene = rest.substr(0, comma);
        rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
        if (std::none_of(scenes.begin(), scenes.end(), [&](const auto& s) { return s.name == scene; }))
            throw InputError("option --extra " + arg + ": \"" + scene +
                             "\" is no --scene of this page (its drift is not known)");
        if (drifting.count(scene) > 0) still += (still.empty() ? "" : ", ") + scene;
    }
    return still.empty() ? "" : "fitted from scenes still compacting over their last fifth: " + still;
}

void writeExtraFits(std::ostream& md, const ReportContent& c, const std::map<std::string, std::string>& drifting) {
    if (c.extras.empty()) return;
    md << "The power laws tau = K xi^(-gamma/2) (Eq. 9) are fitted with xi in percent, as the study "
          "writes Eq. 9 (so K is tau at xi = 1 %, in taps), through the tau of Fig. 2, weighted by "
          "the errors of tau that Fig. 2 draws.\n\n"
       << "| fit | law | parameters | chi^2/dof | note |\n|---|---|---|---|---|\n";
    for (const auto& arg : c.extras) {
        const std::string e = arg.substr(0, arg.find('='));
        const std::string note = extraNote(arg, c.scenes, drifting);
        const auto j = readFitResult(e);
        md << "| " << std::filesystem::path(e).stem().string() << " | " << j["model"].get<std::string>() << " | ";
        if (j["converged"].get<bool>()) {
            std::string parameters;
            for (const auto& [name, p] : j["parameters"].items())
                parameters += (parameters.empty() ? "" : "; ") + name + " = " + valueWithError(p, e + ": parameter " + name);
            md << parameters << " | " << chi2PerDof(j) << " | " << note << " |\n";
        } else {
            md << "not fitted: " << j["message"].get<std::string>() << " | | " << note << " |\n";
        }
    }
    md << "\n";
}

// A TSV file as a Markdown table under its title, its # lines as text.
void writeTsvTable(std::ostream& md, const std::string& title, const std::string& file) {
    md << "## " << title << "\n\n";
    std::istringstream in(readWholeFile(file));
    long columns = 0;  // the header's
    int number = 0;
    for (std::string line; std::getline(in, line);) {
        ++number;
        if (line.empty()) continue;
        if (line[0] == '#') {  // a comment of the table's maker: a line of text under the title
            md << line.substr(line.rfind("# ", 0) == 0 ? 2 : 1) << "\n\n";
            continue;
        }
        const auto cells = std::count(line.begin(), line.end(), '\t') + 1;
        if (columns > 0 && cells != columns)
            throw InputError("option --tsv: " + file + ", line " + std::to_string(number) + ": " +
                             std::to_string(cells) + " columns, the header has " + std::to_string(columns));
        std::string row = "| ";
        for (char ch : line)  // (a '|' in a cell would end it: escaped)
            row += ch == '\t' ? std::string(" | ") : ch == '|' ? std::string("\\|") : std::string(1, ch);
        md << row << " |\n";
        if (columns == 0) {
            columns = cells;
            md << "|";
            for (long k = 0; k < columns; ++k) md << "---|";
            md << "\n";
        }
    }
    md << "\n";
}

// The images, the provenance list, the included files and the figures.
void writeAppendices(std::ostream& md, const ReportContent& c) {
    const auto dir = c.out.parent_path();
    for (const auto& [title, file] : c.images)
        md << "## " << title << "\n\n![" << title << "](" << std::filesystem::relative(file, dir).string() << ")\n\n";
    if (!c.provenance.empty()) {
        md << "## Provenance\n\n";
        for (const auto& [what, value] : c.provenance) md << "- " << what << ": `" << value << "`\n";
        md << "\n";
    }
    for (const auto& f : c.includes) md << readWholeFile(f) << "\n";
    if (c.figures) md << "## Figures\n\n";
    for (std::size_t k = 0; k < c.figurePngs.size(); ++k) {
        const auto& png = c.figurePngs[k];
        md << "### Figure " << k + 1 << "\n\n![Figure " << k + 1 << "](" << std::filesystem::relative(png, dir).string()
           << ")\n\nData: `" << std::filesystem::path(png).replace_extension(".tsv").string() << "`\n\n";
    }
}

}  // namespace

std::string reportPage(const ReportContent& c) {
    std::string models;
    auto costs = runCosts(c.scenes, models);
    std::ostringstream md;
    writeHeader(md, c, models);
    const auto drifting = writeFittedQuantities(md, c, costs);
    writeExtraFits(md, c, drifting);
    for (const auto& [title, file] : c.tables) writeTsvTable(md, title, file);
    writeAppendices(md, c);
    return md.str();
}

}  // namespace tapsim
