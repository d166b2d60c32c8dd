// report: the Markdown page of one scale's reproduction, generated from the
// fit results and the run files, never typed: every figure, the fitted
// quantities with their errors and the CPU time of the runs behind them.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "AtomicFile.h"
#include "Cli.h"
#include "Drift.h"
#include "Errors.h"
#include "FitJson.h"
#include "Laws.h"
#include "ModelVersion.h"
#include "RunFile.h"
#include "RunName.h"
#include "Sqlite.h"

namespace {
const char* kAbout = R"(Writes FILE.md (whole, then renamed), headed by --title (default: the
reproduction at scale S) and the model versions of the runs: a table of
every fitted quantity: for each --scene the Mittag-Leffler fit
DIR/NAME.ml.json (rho_inf, rho_0, tau, alpha with standard errors and
bootstrap errors), the number of runs, their taps, the CPU time the runs
cost (sum of the run files' timings) and the drift of rho over the last
fifth of taps (fit/Drift.h), noted where it is not consistent with zero;
then each --extra fit (power laws, the mobility fits: every parameter with
its error, and a note naming the scenes it is fitted from that are still
compacting); then each --tsv as a Markdown table (its # lines as text) and
each --image embedded, under its title; a list of the --provenance items
(the archive's checksum, ...); each --include file verbatim (hand-written
sections, such as where our choices differ from the study's); with
--figures, the figures DIR/figN.png embedded (all eleven must be there).
Every fit file must be a result of `fit` (NAME.ml.json one of the
mittag-leffler law); any other JSON is refused. The run files of a --scene
must be complete runs of one scene and model version, each run index once,
as many as its fit has runs; the scenes an --extra names must be --scenes of
the page; a file is given to --tsv, --image and --include once.
)";

const char* kExit = "Exit status: 0 done; 2 bad input (the message names the file and what is wrong).\n";

struct SceneRuns {
    std::string name;
    std::vector<std::string> runs;
};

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
    const tapsim::RunFile file(path);  // checks it is a run file (or an archive entry, which has no state)
    tapsim::Database db(path, tapsim::Database::Mode::ReadOnly);
    tapsim::Statement bad(db, "SELECT tap, cpu_seconds FROM timings WHERE NOT (typeof(cpu_seconds) IN ('real', "
                              "'integer') AND cpu_seconds BETWEEN 0 AND 1e12) LIMIT 1");
    if (bad.step())
        throw tapsim::InputError(path + ": timings.cpu_seconds of tap " + bad.text(0) + " is \"" + bad.text(1) +
                                 "\", expected a number of seconds in [0, 1e12]: the file is damaged");
    tapsim::Statement s(db, "SELECT total(cpu_seconds), max(tap) FROM timings");
    s.step();
    const int taps = static_cast<int>(s.integer(1));
    if (taps != file.scene().taps)
        throw tapsim::InputError(path + ": holds taps up to " + std::to_string(taps) + " of its scene's " +
                                 std::to_string(file.scene().taps) + "; finish it (tap " + path + ")");
    return {s.number(0), taps, file.modelVersion(), tapsim::simulationKey(file.scene()), file.runIndex()};
}

// rho(t) of one run file (its analysis_rho table).
std::vector<tapsim::Sample> rhoSeries(const std::string& path) {
    tapsim::Database db(path, tapsim::Database::Mode::ReadOnly);
    tapsim::Statement s(db, "SELECT tap, rho FROM analysis_rho ORDER BY tap");
    std::vector<tapsim::Sample> out;
    while (s.step()) out.push_back({static_cast<int>(s.integer(0)), s.number(1)});
    if (out.empty()) throw tapsim::InputError(path + ": no rho(t) (table analysis_rho is empty): run analyse on it");
    return out;
}

// The drift of a scene's rho over its last fifth, per 100 taps, and the note
// its fitted numbers carry when it is not consistent with zero.
struct SceneDrift {
    std::string cell, note;
};
SceneDrift sceneDrift(const std::vector<std::string>& runs, int taps) {
    const auto window = tapsim::steadyState(taps);
    if (window.last - window.first + 1 < 3) return {"— (fewer than 3 taps in the last fifth)", ""};
    std::vector<std::vector<tapsim::Sample>> series;
    for (const auto& r : runs) series.push_back(rhoSeries(r));
    tapsim::Drift d;
    try {
        d = tapsim::driftOver(series, window);
    } catch (const std::invalid_argument& e) {  // a run without rho(t) at some taps of the window
        throw tapsim::InputError("the runs " + runs.front() + " ...: " + e.what());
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
    const double v = tapsim::fitParameter(p, "value", what);
    if (p.value("fixed", false) && !p.value("measured", false)) {
        std::snprintf(buf, sizeof buf, "%.4g (fixed)", v);
        return buf;
    }
    std::snprintf(buf, sizeof buf, "%.5g ± %.2g", v, tapsim::fitParameter(p, "error", what));
    std::string s = buf;
    if (p.value("measured", false)) s += " (measured)";
    if (p.contains("bootstrap_error")) {
        std::snprintf(buf, sizeof buf, " (bootstrap ± %.2g)", tapsim::fitParameter(p, "bootstrap_error", what));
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
}  // namespace

int main(int argc, char** argv) {
    return tapsim::runMain("report", [&] {
        CLI::App app{kAbout, "report"};
        app.footer(kExit);
        std::string scale, out, figureDir, fitDir, titleArg;
        std::vector<std::string> extras, includes, tableArgs, imageArgs, provenanceArgs;
        std::vector<std::vector<std::string>> sceneArgs;  // NAME RUN.db... per --scene
        app.add_option("--scale", scale, "the scale the page reports")->type_name("S")->required();
        app.add_option("--out", out, "the Markdown page to write")->type_name("FILE.md")->required();
        const auto* figuresOption =
            app.add_option("--figures", figureDir, "embed the figures DIR/figN.png")->type_name("DIR");
        app.add_option("--fits", fitDir, "the folder of the NAME.ml.json fits")->type_name("DIR")->required();
        const auto* titleOption =
            app.add_option("--title", titleArg, "the page title (default: the reproduction at scale S)")->type_name("TEXT");
        app.add_option("--extra", extras,
                       "a fit result to tabulate with every parameter, and the scenes it is fitted from (their drift "
                       "is noted)")
            ->type_name("'FIT.json[=SCENE,...]'");
        app.add_option("--tsv", tableArgs, "a TSV file as a Markdown table, under TITLE")->type_name("'TITLE=FILE.tsv'");
        app.add_option("--image", imageArgs, "an image embedded under TITLE")->type_name("'TITLE=FILE.png'");
        app.add_option("--provenance", provenanceArgs, "an item of the provenance list")->type_name("'WHAT=VALUE'");
        app.add_option("--include", includes, "a Markdown file included verbatim")->type_name("FILE.md");
        app.add_option("--scene", sceneArgs, "a scene's name (its fit: DIR/NAME.ml.json) and its run files")
            ->type_name("NAME RUN.db...")
            ->expected(1, CLI::detail::expected_max_vector_size);
        tapsim::parseOptions(app, argc, argv);
        if (std::find(tapsim::kScales.begin(), tapsim::kScales.end(), scale) == tapsim::kScales.end())
            throw tapsim::InputError("option --scale: expected smoke, quick or paper, got \"" + scale + "\"");
        const auto titled = [](const std::vector<std::string>& args, const char* option, const char* form) {
            std::vector<std::pair<std::string, std::string>> pairs;  // title, file or value
            for (const auto& arg : args) {
                const auto eq = arg.rfind('=');  // the title may hold '=', the file name does not
                if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
                    throw tapsim::InputError(std::string("option ") + option + ": expected '" + form +
                                             "' (neither part empty), got \"" + arg + "\"");
                pairs.emplace_back(arg.substr(0, eq), arg.substr(eq + 1));
            }
            return pairs;
        };
        const auto tables = titled(tableArgs, "--tsv", "TITLE=FILE.tsv"),
                   images = titled(imageArgs, "--image", "TITLE=FILE.png"),
                   provenance = titled(provenanceArgs, "--provenance", "WHAT=VALUE");
        for (const auto& [title, file] : images)
            if (!std::filesystem::is_regular_file(file))
                throw tapsim::InputError("option --image " + title + "=" + file + ": no such image file");
        // (a file given twice would show twice on the page)
        for (const auto& [option, pairs] : {std::pair{"--tsv", &tables}, std::pair{"--image", &images}}) {
            std::vector<std::string> files;
            for (const auto& [title, file] : *pairs) files.push_back(file);
            tapsim::checkDistinctFiles(files, std::string("option ") + option);
        }
        tapsim::checkDistinctFiles(includes, "option --include");
        std::vector<SceneRuns> scenes;
        for (const auto& group : sceneArgs) {
            if (group.size() < 2)
                throw tapsim::InputError("option --scene " + group.front() + ": no run files (NAME RUN.db...)");
            for (const auto& s : scenes)
                if (s.name == group.front()) throw tapsim::InputError("option --scene " + s.name + ": given twice");
            scenes.push_back({group.front(), {group.begin() + 1, group.end()}});
            tapsim::checkDistinctFiles(scenes.back().runs, "option --scene " + group.front());
        }
        const std::optional<std::string> figures =
            figuresOption->count() > 0 ? std::optional(figureDir) : std::nullopt;
        std::vector<std::filesystem::path> figurePngs;  // DIR/figN.png, which the page links: none may be missing
        for (int n = 1; figures && n <= 11; ++n) {
            figurePngs.push_back(std::filesystem::path(*figures) / ("fig" + std::to_string(n) + ".png"));
            if (!std::filesystem::is_regular_file(figurePngs.back()))
                throw tapsim::InputError("option --figures " + *figures + ": " + figurePngs.back().string() +
                                         " is missing; draw the figures first (make figures)");
        }
        const std::filesystem::path fits = fitDir;
        {  // every file read: the page must be none of them
            std::vector<std::string> inputs = includes;
            for (const auto& s : scenes) {
                inputs.insert(inputs.end(), s.runs.begin(), s.runs.end());
                inputs.push_back((fits / (s.name + ".ml.json")).string());
            }
            for (const auto& pairs : {tables, images})
                for (const auto& [title, file] : pairs) inputs.push_back(file);
            for (const auto& arg : extras) inputs.push_back(arg.substr(0, arg.find('=')));
            tapsim::checkOutput("--out", out, inputs);
        }
        tapsim::checkGiven("--fits", fitDir, "the folder of the fits");
        if (titleOption->count() > 0 && titleArg.empty())
            throw tapsim::InputError("option --title: expected the page's title, got \"\"");
        const std::string pageTitle = titleOption->count() > 0 ? titleArg : "Reproduction at scale `" + scale + "`";

        std::map<std::string, RunCost> costs;  // by run file
        std::string models;
        for (const auto& s : scenes) {
            std::map<int, std::string> byIndex;  // (the runs of one scene: one simulation, each index once)
            for (const auto& r : s.runs) {
                const auto& c = costs[r] = runCost(r);
                if (models.find("`" + c.model + "`") == std::string::npos)
                    models += (models.empty() ? "`" : ", `") + c.model + "`";
                if (c.simulation != costs[s.runs.front()].simulation)
                    throw tapsim::InputError("option --scene " + s.name + ": " + r +
                                             " is a run of another scene or model version than " + s.runs.front() +
                                             " (runinfo shows each one's)");
                if (const auto [it, fresh] = byIndex.emplace(c.runIndex, r); !fresh)
                    throw tapsim::InputError("option --scene " + s.name + ": " + r + " and " + it->second +
                                             " are both its run " + std::to_string(c.runIndex));
            }
        }
        std::ostringstream md;
        md << "# " << pageTitle << "\n\n"
           << "Generated by `make` at scale `" << scale << "` from the fit results and run files; "
           << (models.empty() ? std::string("no runs given (option --scene)")
                              : "runs of model version " + models + " (engine/ModelVersion.h)")
           << ", analysis version `"
           << tapsim::kAnalysisVersion << "`. Every number below is read from the results, none is typed.\n\n";
        md << "## Fitted quantities and what they cost\n\n"
           << "Mittag-Leffler law (Eq. 6) fitted to the mean rho(t) over runs for t >= "
           << tapsim::kTransientFrom
           << ", weighted by the standard error of the mean, with rho_0 held at its measured value, the mean over "
              "runs at t = 0 (as the study defines it: its error is the standard error over runs, and it is "
              "measured again in each bootstrap replica); errors from the covariance scaled by chi^2/dof (which "
              "hold rho_0 fixed), and from a bootstrap over runs where there are several.\n\n"
           << "Drift: the slope of rho(t) over the scene's last fifth of taps, per 100 taps, fitted to each run "
              "and averaged over runs (error: the standard error over runs; fit/Drift.h); where it differs from "
              "zero by more than two errors the note says so.\n\n"
           << "| scene | runs | taps | CPU s | rho_inf | rho_0 | tau (taps) | alpha | chi^2/dof | drift | note |\n"
           << "|---|---|---|---|---|---|---|---|---|---|---|\n";
        double total = 0;
        std::map<std::string, std::string> drifting;  // scene -> its note, for the scenes still compacting
        for (const auto& s : scenes) {
            double cpu = 0;
            int taps = 0;
            for (const auto& r : s.runs) {
                cpu += costs[r].cpuSeconds;
                taps = costs[r].taps;
            }
            total += cpu;
            const auto path = fits / (s.name + ".ml.json");
            const auto j = tapsim::readFitResult(path.string());
            if (const auto fitted = j["runs"].get<std::size_t>(); fitted > 0 && fitted != s.runs.size())
                throw tapsim::InputError(path.string() + ": fitted to " + std::to_string(fitted) + " runs, but --scene " +
                                         s.name + " gives " + std::to_string(s.runs.size()) + " run files");
            const auto drift = sceneDrift(s.runs, taps);
            if (!drift.note.empty()) drifting[s.name] = drift.note;
            md << "| " << s.name << " | " << s.runs.size() << " | " << taps << " | " << std::lround(cpu) << " | ";
            if (j["converged"].get<bool>()) {
                if (j["model"] != "mittag-leffler")
                    throw tapsim::InputError(path.string() + ": expected a mittag-leffler fit, got model " +
                                             j["model"].dump());
                auto param = [&](const char* name) {
                    return valueWithError(tapsim::parameterOf(j, name, path.string()), path.string() + ": parameter " + name);
                };
                md << param("rho_inf") << " | " << param("rho_0") << " | " << param("tau") << " | " << param("alpha")
                   << " | " << chi2PerDof(j) << " | " << drift.cell << " | ";
                std::string notes;
                for (const auto& n : j.value("notes", nlohmann::json::array()))
                    notes += (notes.empty() ? "" : "; ") + n.get<std::string>();
                if (!drift.note.empty()) notes += (notes.empty() ? "" : "; ") + drift.note;
                md << notes << " |\n";
            } else {
                md << "— | — | — | — | — | " << drift.cell << " | not fitted: " << j["message"].get<std::string>()
                   << (drift.note.empty() ? "" : "; " + drift.note) << " |\n";
            }
        }
        md << "\nCPU time of all these runs: " << std::lround(total) << " s.\n\n";
        if (!extras.empty()) {
            md << "The power laws tau = K xi^(-gamma/2) (Eq. 9) are fitted with xi in percent, as the study "
                  "writes Eq. 9 (so K is tau at xi = 1 %, in taps), through the tau of Fig. 2, weighted by "
                  "the errors of tau that Fig. 2 draws.\n\n"
               << "| fit | law | parameters | chi^2/dof | note |\n|---|---|---|---|---|\n";
            for (const auto& arg : extras) {
                const auto eq = arg.find('=');
                const std::string e = arg.substr(0, eq);
                std::string still;  // the scenes it is fitted from that are still compacting
                for (std::string rest = eq == std::string::npos ? "" : arg.substr(eq + 1); !rest.empty();) {
                    const auto comma = rest.find(',');
                    const std::string scene = rest.substr(0, comma);
                    rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
                    if (std::none_of(scenes.begin(), scenes.end(), [&](const auto& s) { return s.name == scene; }))
                        throw tapsim::InputError("option --extra " + arg + ": \"" + scene +
                                                 "\" is no --scene of this page (its drift is not known)");
                    if (drifting.count(scene) > 0) still += (still.empty() ? "" : ", ") + scene;
                }
                const std::string note =
                    still.empty() ? "" : "fitted from scenes still compacting over their last fifth: " + still;
                const auto j = tapsim::readFitResult(e);
                md << "| " << std::filesystem::path(e).stem().string() << " | " << j["model"].get<std::string>()
                   << " | ";
                if (j["converged"].get<bool>()) {
                    std::string parameters;
                    for (const auto& [name, p] : j["parameters"].items())
                        parameters += (parameters.empty() ? "" : "; ") + name + " = " +
                                      valueWithError(p, e + ": parameter " + name);
                    md << parameters << " | " << chi2PerDof(j) << " | " << note << " |\n";
                } else {
                    md << "not fitted: " << j["message"].get<std::string>() << " | | " << note << " |\n";
                }
            }
            md << "\n";
        }
        for (const auto& [title, file] : tables) {
            md << "## " << title << "\n\n";
            std::istringstream in(tapsim::readWholeFile(file));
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
                    throw tapsim::InputError("option --tsv: " + file + ", line " + std::to_string(number) + ": " +
                                             std::to_string(cells) + " columns, the header has " +
                                             std::to_string(columns));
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
        const auto dir = std::filesystem::path(out).parent_path();
        for (const auto& [title, file] : images)
            md << "## " << title << "\n\n![" << title << "](" << std::filesystem::relative(file, dir).string()
               << ")\n\n";
        if (!provenance.empty()) {
            md << "## Provenance\n\n";
            for (const auto& [what, value] : provenance) md << "- " << what << ": `" << value << "`\n";
            md << "\n";
        }
        for (const auto& f : includes) md << tapsim::readWholeFile(f) << "\n";
        if (figures) md << "## Figures\n\n";
        for (std::size_t k = 0; k < figurePngs.size(); ++k) {
            const auto& png = figurePngs[k];
            md << "### Figure " << k + 1 << "\n\n![Figure " << k + 1 << "]("
               << std::filesystem::relative(png, std::filesystem::path(out).parent_path()).string()
               << ")\n\nData: `" << std::filesystem::path(png).replace_extension(".tsv").string() << "`\n\n";
        }
        tapsim::writeFileAtomically(out, md.str());
        return 0;
    });
}
