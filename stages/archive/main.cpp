// archive: the compact, citable form of analysed runs (data/archive).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "ArchiveEntry.h"
#include "AtomicFile.h"
#include "Cli.h"
#include "Errors.h"
#include "FitJson.h"
#include "JsonReader.h"
#include "RunFile.h"
#include "SceneFile.h"
#include "Sha256.h"

#include "Checksums.h"
#include "Metadata.h"
#include "ModelVersion.h"
#include "RunName.h"

namespace {
const char* kAbout = R"(An archive entry (format tapsim-archive/1, data/archive/README.md) is an
analysed run reduced to what the figures and a reader of the dataset need:
the per-tap observables of every tap (table columns listed in the README),
pore histograms only at the taps in --histogram-taps, positions and arch
members only at the taps in --position-taps; the full run's results digest
and analysis digest are recorded in run key "archive". The entry is itself
an SQLite file with the run file's table and column names, so the pipeline's
tools (collect, archtrack, report) read it like a run file.

`archive SUBCOMMAND --help` explains each subcommand.
)";

const char* kPack = R"(Writes ENTRY.db (whole, then renamed) from a complete RUN.db and its analysis
(the analysis file --analysis, made by analyse --out for this run; without
it, the analysis tables in RUN.db), which must match SCENE.json (the planned
scene). The pipeline's figures read such entries, made from the local runs or
unpacked from the archive, so they are drawn from what the archive keeps.
)";
const char* kScene = R"(Writes the scene an entry was simulated and analysed with, to re-simulate it
(settle --run INDEX, tap --until, analyse); its "runs" is the entry's run
index + 1 (the entry does not record how many runs its scene has, and that
does not change a run).
)";
const char* kCompare = R"(Compares a re-simulated, analysed RUN.db (it may stop early: tap --until)
with ENTRY.db, bit for bit, at every archived row up to RUN.db's last tap; a
run of full length is also compared by its results and analysis digests.
Prints one line: the tables compared and, if values differ, the tables where.
)";
const char* kMetadata = "Writes DIR/datacite.json and DIR/ro-crate-metadata.json for the entries\n"
                        "(compressed copies in --entries DIR, named ENTRY.db.xz, each an xz file).\n";
const char* kCheck = R"(Checks an archive folder without re-simulating it (make verify): SHA256SUMS
lists every file but itself, each with its SHA-256; the RO-Crate's SHA-256
and size of each entry; every run of every scene in DIR/scenes is an entry,
every entry is one of them, and each entry's content (model version, scene,
run index, analysis settings) hashes to its name and holds every tap of its
scene, in its taps table and in each analysis table (those of the taps the
figures draw: every one of them). Prints one line per check and one per
problem found.
)";

const char* kFits = R"(Compares the cached fits of an archive (DIR/fits/<key>.json, .curve.tsv) with
the fits the figure rules made again from its entries into the fit cache
CACHE, without --cache-from (make verify): each cached fit must have been made
again (its key: the fit's code, options and input bytes) with its convergence,
chi2, every parameter's value, error and bootstrap error and its curve the
same to a relative 1e-9. Prints one line per problem and one summary line.
)";

const char* kExit = R"(Exit status: 0 done (compare: identical; check: no problem); 1 compare found
a difference, check a problem; 2 bad input (the message names the file, key
or option).
)";

int pack(const tapsim::PackRequest& request) {
    tapsim::packEntry(request);
    return 0;
}

int scene(const std::string& entryPath, const std::string& out) {
    tapsim::writeFileAtomically(out, tapsim::entrySceneToResimulate(entryPath).dump(2) + "\n");
    return 0;
}

int compare(const std::string& entryPath, const std::string& runPath, const std::string& analysisOption) {
    const auto c = tapsim::compareWithEntry(entryPath, runPath, analysisOption);
    std::cout << entryPath << " vs " << runPath << " (taps -1.." << c.lastTap << "; " << c.tables << "): "
              << (c.differ.empty() ? "every archived value identical" : "archived values DIFFER (in " + c.differ + ")");
    if (c.fullLength)
        std::cout << "; results digest " << (c.resultsIdentical ? "identical" : "DIFFERS") << "; analysis digest "
                  << (c.analysisIdentical ? "identical" : "DIFFERS");
    std::cout << "\n";
    return c.identical() ? 0 : 1;
}

// `archive check DIR`: what can be checked of an archive without
// re-simulating it. Each problem found is one line; the result one line per check.
class ArchiveCheck {
public:
    ArchiveCheck(std::filesystem::path dir, std::string model) : dir_(std::move(dir)), model_(std::move(model)) {
        if (!std::filesystem::is_directory(dir_))
            throw tapsim::InputError("archive check: " + dir_.string() + " is not a folder");
        if (!std::filesystem::exists(dir_ / "SHA256SUMS"))
            throw tapsim::InputError("archive check: " + (dir_ / "SHA256SUMS").string() +
                                     ": missing (is it an archive? `make archive` writes one)");
    }

    // SHA256SUMS: every line well formed, every file it lists present with that
    // SHA-256, and no file of the folder unlisted.
    void checksums() {
        const auto listed = tapsim::parseChecksums(
            tapsim::readWholeFile((dir_ / "SHA256SUMS").string()),
            [this](int line, const std::string& what) { problem("SHA256SUMS line " + std::to_string(line) + ": " + what); });
        int matching = 0;
        for (const auto& [file, hash] : listed) {
            const auto path = dir_ / file;
            if (file == "SHA256SUMS" || file.find("..") != std::string::npos || file[0] == '/') {
                problem("SHA256SUMS: lists " + file + ", which is not a file of the archive");
            } else if (!std::filesystem::is_regular_file(path)) {
                problem(file + ": listed in SHA256SUMS, missing");
            } else if (sha256Of(path) != hash) {
                problem(file + ": its SHA-256 is not the one SHA256SUMS lists (changed or damaged)");
            } else {
                ++matching;
            }
        }
        int files = 0;
        for (const auto& e : std::filesystem::recursive_directory_iterator(dir_)) {
            if (!e.is_regular_file()) continue;
            const std::string file = std::filesystem::relative(e.path(), dir_).string();
            if (file == "SHA256SUMS") continue;
            ++files;
            if (!listed.count(file)) problem(file + ": not listed in SHA256SUMS");
        }
        report("SHA256SUMS lists " + std::to_string(listed.size()) + " files, " + std::to_string(matching) +
               " of them present with that SHA-256; the folder holds " + std::to_string(files) + " files besides it");
    }

    // ro-crate-metadata.json: the SHA-256 and size it records of every entry.
    void roCrate() {
        const auto path = dir_ / "ro-crate-metadata.json";
        std::set<std::string> recorded;
        int matching = 0;
        try {
            const auto j = nlohmann::json::parse(tapsim::readWholeFile(path.string()));
            for (const auto& item : j.at("@graph")) {
                const std::string id = item.value("@id", "");
                if (id.rfind("runs/", 0) != 0) continue;
                recorded.insert(id);
                const auto file = dir_ / id;
                if (!std::filesystem::is_regular_file(file)) {
                    problem("ro-crate-metadata.json: records " + id + ", which is missing");
                } else if (item.value("sha256", "") != sha256Of(file) ||
                           item.value("contentSize", "") != std::to_string(std::filesystem::file_size(file))) {
                    problem(id + ": its SHA-256 or size is not the one ro-crate-metadata.json records");
                } else {
                    ++matching;
                }
            }
        } catch (const std::exception& e) {
            problem("ro-crate-metadata.json: cannot be read as an RO-Crate (" + std::string(e.what()) + ")");
        }
        for (const auto& entry : entries())
            if (!recorded.count("runs/" + entry)) problem("runs/" + entry + ": not recorded in ro-crate-metadata.json");
        report("ro-crate-metadata.json records " + std::to_string(recorded.size()) + " entries, " +
               std::to_string(matching) + " of them with the SHA-256 and size of the file");
    }

    // The entries against the scenes: every run of every scene in scenes/ is
    // an entry named by the hash of what determines it, every entry is one of
    // them, and each entry's content (model version, scene, run index,
    // analysis settings) hashes to its name and holds every tap of its scene
    // (taps and analysis tables, tapsim::entryGap).
    void entriesAgainstScenes() {
        std::map<std::string, std::pair<std::string, int>> expected;  // entry -> scene, run index
        std::map<std::string, tapsim::SceneFile> scenes;
        if (std::filesystem::is_directory(dir_ / "scenes"))
            for (const auto& e : std::filesystem::directory_iterator(dir_ / "scenes")) {
                if (e.path().extension() != ".json") continue;
                const std::string name = e.path().stem().string();
                try {
                    const tapsim::SceneFile scene = tapsim::readScene(e.path().string(), model_);
                    for (int r = 0; r < scene.runs; ++r) {
                        const std::string run = tapsim::runName(scene, r);
                        expected[run + "." + tapsim::analysisName(run, scene.analysis) + ".db.xz"] = {name, r};
                    }
                    scenes.emplace(name, scene);
                } catch (const tapsim::InputError& err) {
                    problem(std::string("scenes/") + e.path().filename().string() + ": " + err.what());
                }
            }
        int sound = 0;
        const auto present = entries();
        for (const auto& entry : present) {
            const auto it = expected.find(entry);
            if (it == expected.end()) {
                problem("runs/" + entry + ": not a run of the scenes in scenes/ (under model version " + model_ +
                        " where a scene names none)");
                continue;
            }
            const auto& [sceneName, index] = it->second;
            if (entryMatches("runs/" + entry, entry, sceneName, index, scenes.at(sceneName))) ++sound;
        }
        for (const auto& [entry, run] : expected)
            if (!present.count(entry))
                problem("runs/" + entry + ": missing (run " + std::to_string(run.second) + " of scene " + run.first + ")");
        report(std::to_string(present.size()) + " entries for the " + std::to_string(expected.size()) + " runs of the " +
               std::to_string(scenes.size()) + " scenes in scenes/; " + std::to_string(sound) +
               " of them named by the hash of the model version, scene, run index and analysis settings they hold, "
               "with every tap of their scene in every table");
    }

    // fits/: every file the fit result <key>.json of a figure, named by its
    // cache key (which hashes the fit's code, options and input bytes: make
    // verify fits it again from the entries, `archive fits`), or its curve
    // <key>.curve.tsv; each result readable as one (fit/README.md, "Output"),
    // with the input columns its curve is headed by.
    void fits() {
        const auto folder = dir_ / "fits";
        if (!std::filesystem::is_directory(folder)) {
            report("no fits/ (no cached fit; make figures fits every one it draws)");
            return;
        }
        int results = 0, curves = 0;
        for (const auto& e : std::filesystem::directory_iterator(folder)) {
            const std::string file = e.path().filename().string(), id = "fits/" + file;
            const std::string key = file.substr(0, 64);
            const std::string suffix = file.size() > 64 ? file.substr(64) : "";
            if (key.size() != 64 || key.find_first_not_of("0123456789abcdef") != std::string::npos || (suffix != ".json" && suffix != ".curve.tsv")) {
                problem(id + ": not a fit result <key>.json or curve <key>.curve.tsv (key: 64 hex digits)");
                continue;
            }
            const auto result = folder / (key + ".json");
            try {
                const auto j = tapsim::readFitResult(result.string());
                const auto& input = j.at("input");
                const std::string columns = input.at("x").get<std::string>() + "\t" + input.at("y").get<std::string>();
                input.at("file").get<std::string>();
                if (suffix == ".json") {
                    if (j.value("cache_key", "") != key)
                        problem(id + ": its cache_key " + j.value("cache_key", "(none)") + " is not its name");
                    else
                        ++results;
                } else {
                    const std::string text = tapsim::readWholeFile(e.path().string());
                    if (text.substr(0, text.find('\n')) != columns)
                        problem(id + ": its header is not the columns of " + key + ".json (" + columns + ")");
                    else
                        ++curves;
                }
            } catch (const std::exception& err) {
                problem(id + (suffix == ".json" ? ": " : ": the curve of " + result.filename().string() + ", which ") +
                        "is no fit result with its input (file, x, y): " + err.what());
            }
        }
        report("fits/ holds " + std::to_string(results) + " fit results named by their cache keys, " +
               std::to_string(curves) + " of them with their curves (make verify fits them again from the entries)");
    }

    int finish() const {
        for (const auto& line : problems_) std::cout << "archive check: " << dir_.string() << ": PROBLEM " << line << "\n";
        for (const auto& line : reports_) std::cout << "archive check: " << dir_.string() << ": " << line << "\n";
        if (!problems_.empty())
            std::cout << "archive check: " << problems_.size() << " problems; restore the archive (git checkout -- "
                      << dir_.string() << ") or rebuild it (make archive)\n";
        return problems_.empty() ? 0 : 1;
    }

private:
    void problem(const std::string& line) { problems_.push_back(line); }
    void report(const std::string& line) { reports_.push_back(line); }

    static std::string sha256Of(const std::filesystem::path& path) {
        return tapsim::sha256Hex(tapsim::readWholeFile(path.string()));
    }

    std::set<std::string> entries() const {
        std::set<std::string> names;
        if (std::filesystem::is_directory(dir_ / "runs"))
            for (const auto& e : std::filesystem::directory_iterator(dir_ / "runs"))
                if (e.is_regular_file()) names.insert(e.path().filename().string());
        return names;
    }

    bool entryMatches(const std::string& id, const std::string& entry, const std::string& sceneName, int index,
                      const tapsim::Scene& scene) {
        const auto tmp = std::filesystem::temp_directory_path() /
                         ("tapsim-check-" + std::to_string(getpid()) + "-" + entry.substr(0, 20) + ".db");
        struct Remove {
            std::filesystem::path p;
            ~Remove() { std::filesystem::remove(p); }
        } removeTmp{tmp};
        std::string why;
        try {
            decompress(dir_ / id, tmp);
            const tapsim::RunFile run(tmp.string());
            const auto record = tapsim::entryRecord(tmp.string());
            const std::string name = tapsim::runName(run.scene(), run.runIndex());
            if (name + "." + tapsim::analysisName(name, record.at("analysis")) + ".db.xz" != entry)
                why = "its content (model version " + run.modelVersion() + ", run index " +
                      std::to_string(run.runIndex()) + ", its scene and analysis settings) hashes to another name";
            else if (record.at("scene_name") != sceneName || run.runIndex() != index)
                why = "holds run " + std::to_string(run.runIndex()) + " of scene " + record.at("scene_name").dump() +
                      ", expected run " + std::to_string(index) + " of " + sceneName;
            else
                why = tapsim::entryGap(tmp.string(), record, scene.taps);
        } catch (const std::exception& e) {
            why = std::string("cannot be read as an entry: ") + e.what();
        }
        if (!why.empty()) problem(id + ": " + why);
        return why.empty();
    }

    static void decompress(const std::filesystem::path& xz, const std::filesystem::path& out) {
        std::string quoted = "'";
        for (char c : xz.string()) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
        std::FILE* in = popen(("xz -dc -- " + quoted + "' 2>/dev/null").c_str(), "r");
        if (!in) throw std::runtime_error("cannot run xz");
        std::string bytes;
        char buf[1 << 16];
        for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, in)) > 0;) bytes.append(buf, n);
        if (pclose(in) != 0) throw tapsim::InputError("not an xz file (xz -dc fails)");
        tapsim::writeFileAtomically(out.string(), bytes);
    }

    std::filesystem::path dir_;
    std::string model_;  // of the scenes in scenes/ that do not name one
    std::vector<std::string> problems_, reports_;
};

int check(const std::string& dir, const std::string& model) {
    ArchiveCheck c(dir, model);
    c.checksums();
    c.roCrate();
    c.entriesAgainstScenes();
    c.fits();
    return c.finish();
}

// Fits made again agree with the cached ones to this relative difference
// (the same code and input give the same bits; another compiler or libm may
// move the last ones).
constexpr double kFitTolerance = 1e-9;

bool agree(const nlohmann::json& a, const nlohmann::json& b) {
    if (a.is_null() || b.is_null() || !a.is_number() || !b.is_number()) return a == b;
    const double x = a.get<double>(), y = b.get<double>();
    return std::abs(x - y) <= kFitTolerance * std::max(std::abs(x), std::abs(y));
}

// What differs between a cached fit and the same fit made again (empty if
// nothing): convergence, chi2, each parameter's value and errors, the curve.
std::string fitDifference(const std::filesystem::path& cached, const std::filesystem::path& refitted) {
    const auto a = tapsim::readFitResult(cached.string()), b = tapsim::readFitResult(refitted.string());
    const auto shown = [](const nlohmann::json& v) { return v.is_number() ? tapsim::formatNumber(v.get<double>()) : v.dump(); };
    if (a.at("converged") != b.at("converged"))
        return "converged " + a.at("converged").dump() + " cached, " + b.at("converged").dump() + " re-derived";
    for (const char* k : {"chi2", "runs"})
        if (!agree(a.value(k, nlohmann::json()), b.value(k, nlohmann::json())))
            return std::string(k) + " " + shown(a.value(k, nlohmann::json())) + " cached, " +
                   shown(b.value(k, nlohmann::json())) + " re-derived";
    const auto &pa = a.at("parameters"), &pb = b.at("parameters");
    for (const auto& [name, p] : pa.items()) {
        if (!pb.contains(name)) return "parameter " + name + ": not in the fit made again";
        for (const char* k : {"value", "error", "bootstrap_error"})
            if (!agree(p.value(k, nlohmann::json()), pb.at(name).value(k, nlohmann::json())))
                return "parameter " + name + ": " + k + " " + shown(p.value(k, nlohmann::json())) + " cached, " +
                       shown(pb.at(name).value(k, nlohmann::json())) + " re-derived from the archived runs";
    }
    if (pa.size() != pb.size()) return "the fit made again has other parameters";
    auto curveOf = [](const std::filesystem::path& json) {
        auto curve = json;
        curve.replace_extension(".curve.tsv");
        return std::filesystem::exists(curve) ? std::optional(tapsim::readWholeFile(curve.string())) : std::nullopt;
    };
    const auto ca = curveOf(cached), cb = curveOf(refitted);
    if (ca.has_value() != cb.has_value()) return ca ? "the fit made again has no curve" : "the cached fit has no curve";
    if (ca) {
        const auto lines = [](const std::string& text) {
            std::vector<std::vector<std::string>> rows;
            std::istringstream in(text);
            for (std::string line; std::getline(in, line);) {
                std::istringstream words(line);
                rows.emplace_back();
                for (std::string w; words >> w;) rows.back().push_back(w);
            }
            return rows;
        };
        const auto ra = lines(*ca), rb = lines(*cb);
        if (ra.size() != rb.size()) return "its curve has " + std::to_string(rb.size()) + " lines made again, not " +
                                           std::to_string(ra.size());
        for (std::size_t k = 0; k < ra.size(); ++k) {
            bool same = ra[k].size() == rb[k].size() && (k > 0 || ra[k] == rb[k]);
            for (std::size_t c = 0; same && k > 0 && c < ra[k].size(); ++c)
                same = agree(std::stod(ra[k][c]), std::stod(rb[k][c]));
            if (!same) return "its curve differs at line " + std::to_string(k + 1);
        }
    }
    return "";
}

// `archive fits DIR --refitted CACHE`: the archive's cached fits against the
// same fits made again from its entries by the figure rules into the fit
// cache CACHE (make verify): every cached fit is made again (the same cache
// key: the same fit code, options and input bytes, collected from the
// entries) and agrees, parameter by parameter, with it.
int compareFits(const std::string& dir, const std::string& refitted) {
    namespace fs = std::filesystem;
    const auto keysIn = [](const fs::path& folder) {
        std::set<std::string> keys;
        if (fs::is_directory(folder))
            for (const auto& e : fs::directory_iterator(folder))
                if (e.path().extension() == ".json") keys.insert(e.path().stem().string());
        return keys;
    };
    if (!fs::is_directory(refitted))
        throw tapsim::InputError("option --refitted: " + refitted + " is not a folder (the fit cache of the fits made again)");
    const auto cached = keysIn(fs::path(dir) / "fits"), made = keysIn(refitted);
    std::vector<std::string> problems;
    std::size_t agreeing = 0;
    for (const auto& key : cached) {
        const fs::path file = fs::path(dir) / "fits" / (key + ".json");
        const auto j = tapsim::readFitResult(file.string());
        const std::string what = "fits/" + key + ".json (" + j.at("model").get<std::string>() + " fit of " +
                                 j.at("input").at("file").get<std::string>() + ")";
        if (!made.count(key)) {
            problems.push_back(what + ": not made again from the archived runs by the figure rules (another fit "
                               "code, options or input: refresh the fits, make archive-fits)");
            continue;
        }
        if (const std::string d = fitDifference(file, fs::path(refitted) / (key + ".json")); !d.empty())
            problems.push_back(what + ": " + d);
        else
            ++agreeing;
    }
    std::size_t uncached = 0;
    for (const auto& key : made) uncached += cached.count(key) ? 0 : 1;
    for (const auto& line : problems) std::cout << "archive fits: " << dir << ": PROBLEM " << line << "\n";
    std::cout << "archive fits: " << dir << ": " << agreeing << " of the " << cached.size()
              << " cached fits made again from the archived runs by the figure rules, every parameter, error and curve "
                 "as cached (to a relative "
              << tapsim::formatNumber(kFitTolerance) << ")";
    if (uncached > 0) std::cout << "; " << uncached << " fits the figures draw are not cached (make figures computes them)";
    std::cout << "\n";
    return problems.empty() ? 0 : 1;
}

int metadata(const std::string& outDir, const std::string& commit, const std::string& date,
             const std::string& entriesDir, const std::vector<std::string>& paths) {
    tapsim::checkDatasetOptions(commit, date);
    tapsim::checkDistinctFiles(paths, "the entries");
    std::vector<tapsim::EntrySummary> entries;
    for (const auto& path : paths) {
        const auto record = tapsim::entryRecord(path);
        const tapsim::RunFile entry(path);
        tapsim::EntrySummary e;
        e.name = std::filesystem::path(path).filename().string() + ".xz";
        e.compressedPath = (std::filesystem::path(entriesDir) / e.name).string();
        e.sceneName = record.at("scene_name");
        e.runIndex = entry.runIndex();
        e.seed = entry.seed();
        e.sceneSeed = entry.scene().seed;
        e.lastTap = record.at("last_tap");
        e.cpuSeconds = record.at("cpu_seconds");
        e.resultsDigest = record.at("results_digest");
        e.modelVersion = entry.modelVersion();
        entries.push_back(e);
    }
    tapsim::writeDatasetMetadata(outDir, commit, date, entries);
    return 0;
}
}  // namespace

int main(int argc, char** argv) {
    return tapsim::runMain("archive", [&] {
        CLI::App app{kAbout, "archive"};
        app.footer(kExit);
        app.require_subcommand(1);
        std::string run, analysis, entry, sceneFile, out, histogramTaps, positionTaps, outDir, commit, date, entriesDir, dir,
            model = tapsim::kModelVersion;
        std::vector<std::string> entries;
        const char* list = "\n(LIST: comma-separated taps T, ranges A:B or strided ranges A:B:S, inclusive)";

        auto* packing = app.add_subcommand("pack", "an archive entry from an analysed run")->description(kPack);
        packing->add_option("RUN.db", run, "the analysed run file")->type_name("")->required();
        packing->add_option("--analysis", analysis, "the run's analysis file (analyse --out); default: RUN.db's tables")
            ->type_name("FILE.db");
        packing->add_option("--scene", sceneFile, "the planned scene of the run")->type_name("SCENE.json")->required();
        packing->add_option("--out", out, "the entry to write")->type_name("ENTRY.db")->required();
        packing->add_option("--histogram-taps", histogramTaps, std::string("the taps whose pore histograms are kept") + list)
            ->type_name("LIST");
        packing->add_option("--position-taps", positionTaps,
                            std::string("the taps whose positions and arch members are kept") + list)
            ->type_name("LIST");

        auto* scening = app.add_subcommand("scene", "the scene to re-simulate an entry with")->description(kScene);
        scening->add_option("ENTRY.db", entry, "the (decompressed) entry")->type_name("")->required();
        scening->add_option("--out", out, "the scene to write")->type_name("SCENE.json")->required();

        auto* comparing = app.add_subcommand("compare", "an entry against its re-simulated run")->description(kCompare);
        comparing->add_option("ENTRY.db", entry, "the (decompressed) entry")->type_name("")->required();
        comparing->add_option("RUN.db", run, "the re-simulated, analysed run")->type_name("")->required();
        comparing->add_option("--analysis", analysis, "the run's analysis file (analyse --out); default: RUN.db's tables")
            ->type_name("FILE.db");

        auto* describing =
            app.add_subcommand("metadata", "DataCite and RO-Crate records of the entries")->description(kMetadata);
        describing->add_option("--out-dir", outDir, "where the records go")->type_name("DIR")->required();
        describing->add_option("--commit", commit, "the source commit")->type_name("ID")->required();
        describing->add_option("--date", date, "the publication date")->type_name("YYYY-MM-DD")->required();
        describing->add_option("--entries", entriesDir, "the folder of the compressed entries")->type_name("DIR")->required();
        describing->add_option("ENTRY.db", entries, "the (decompressed) entries")->type_name("")->required();

        auto* checking = app.add_subcommand("check", "an archive folder, without re-simulating it")->description(kCheck);
        checking->add_option("DIR", dir, "the archive folder")->type_name("")->required();
        checking->add_option("--model", model,
                             "the model version of the scenes in DIR/scenes without the\n"
                             "key \"model\" (default: the engine's current version)")
            ->type_name("VERSION");

        std::string refitted;
        auto* fitting = app.add_subcommand("fits", "an archive's cached fits against the same fits made again")
                            ->description(kFits);
        fitting->add_option("DIR", dir, "the archive folder")->type_name("")->required();
        fitting->add_option("--refitted", refitted, "the fit cache the figure rules fitted into (make verify)")
            ->type_name("CACHE")
            ->required();

        tapsim::parseOptions(app, argc, argv);
        for (const auto* sub : {packing, comparing})  // (an empty one would read as none: RUN.db's own tables)
            if (sub->parsed() && sub->count("--analysis") > 0)
                tapsim::checkGiven("--analysis", analysis, "the run's analysis file");
        if (packing->parsed()) {
            tapsim::checkOutput("--out", out, {run, analysis, sceneFile});
            return pack({run, analysis, sceneFile, out, histogramTaps, positionTaps});
        }
        if (scening->parsed()) {
            tapsim::checkOutput("--out", out, {entry});
            return scene(entry, out);
        }
        if (comparing->parsed()) return compare(entry, run, analysis);
        if (describing->parsed()) return metadata(outDir, commit, date, entriesDir, entries);
        if (fitting->parsed()) return compareFits(dir, refitted);
        tapsim::checkModelOption(model);
        return check(dir, model);
    });
}
