// plan: turns the scene files into the Makefile fragment of one scale.
//
// Each scene file holds a scene plus "scales": {"smoke": {...}, "quick": {...},
// "paper": {...}}, JSON merge patches (RFC 7386) applied to the scene for that
// scale. plan writes the scene of each scale to OUT_DIR/<name>.json and a
// Makefile fragment naming every run file by the hash of what determines it
// (the scene's simulation part, the run index, the model version), so that
// Make decides reruns by content: a changed value gives new names, an
// untouched scene keeps its names and nothing of it reruns.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "AnalysisSettings.h"
#include "FreeVolumes.h"
#include "AtomicFile.h"
#include "Checksums.h"
#include "Cli.h"
#include "Drift.h"
#include "Errors.h"
#include "JsonReader.h"
#include "ModelVersion.h"
#include "RunName.h"
#include "SceneFile.h"
#include "Sha256.h"

namespace {
const char* kAbout = R"(Reads every DIR/*.json scene file (one holding "extends": "PATH" is the
scene file PATH, relative to its folder, with the rest of it applied as a
JSON merge patch; one holding "variant_of": [PATH, ...] is that patch
applied to each of those, one scene each, named <their name>.<its name>; its
"label", what the choice is for the budget's tables, is no part of them),
applies each of its "scales" patches (smoke, quick and
paper, each required) and checks every result as a scene, writes the one
for SCALE to OUT_DIR/<name>.json and writes
OUT_DIR/plan.mk: for each scene the list of its run files
RUNS_DIR/<hash>.db, where <hash> is the SHA-256 (first 20 hex digits) of the
model version, the scene's simulation part (everything but analysis, runs
and description) and the run index; and a rule per run file that calls the
Makefile's `simulate` macro (one rule per file: scenes that differ only in
their analysis share their runs). Beside each run file, its analysis file
RUNS_DIR/<hash>.<analysis hash>.db (named by the analysis version and the
scene's analysis settings; `analyse_run` macro), and its entry
$(ARCHIVE_WORK)/<hash>.<analysis hash>.db (`pack_run` macro: the run reduced
to what the figures and the archive keep), which the figures read. Files
that exist are up to date by their names alone.

With --archive-dir, a run whose archive entry ARCHIVE_DIR/runs/<hash>.<analysis
hash>.db.xz exists (and matches its line in ARCHIVE_DIR/SHA256SUMS: an entry
that is not listed there, or whose SHA-256 differs, is refused) is read by
the figures from that entry (unpacked by the
`unpack` macro to $(ARCHIVE_UNPACKED)/<hash>.<analysis hash>.db) instead of
being simulated, and gets a target verify-<hash> (`verify_run` macro).
ARCHIVE_DIR must be a folder, and OUT_DIR not in it; a SHA256SUMS with a
malformed line or a file listed twice is refused.

Names: a scene file's name (without .json) is made of letters, digits and
. _ - and starts with a letter or digit; folders may also hold / and +. Any
other character would be read by Make or the shell, and is refused; so are
two scene names with the same VAR.

Variables per scene (VAR: the scene name with . and - as _): SCENE_VAR,
TAPS_VAR, DISKS_VAR (its number of disks), STEADY_VAR (the scene's steady state, FIRST:LAST: its last fifth
of taps, the window of Fig. 7's P(v)), SWITCH_VAR (for a scene whose
intensity changes: its last tap at the first intensity, t_w), XI_PERCENT_VAR
(for a scene whose intensity does not change: that intensity in percent,
3 for 3 %, as the study writes Eq. 9), MODEL_VAR,
OBSERVABLES_VAR (what its analysis settings compute), RUNS_VAR (the
entries the figures read: packed from the runs, or unpacked from the
archive), ENTRIES_VAR (the entries packed from the runs, for the archive);
and PLANNED_SCENES, PLANNED_RUNS, PLANNED_ANALYSES (the analysis files),
PLANNED_ENTRIES, ARCHIVED_RUNS, VERIFY_SAMPLE (the first run
of each archived scene, re-simulated up to the scene's smoke-scale taps) and
VERIFY_ALL (every archived run in full); FREE_VOLUME_BIN_WIDTH, the bin
width of the pore histograms (for the figures).
)";

const char* kExit = R"(Exit status: 0 done; 2 a scene file, a name, an option or an archive entry is
wrong (the message names the file, key or option and what to do).
)";

// Names reach Make (targets, variables, $(call) arguments) and the shell of
// its recipes unquoted, so they are kept to an alphabet neither gives a
// meaning: scene names letters, digits, '.', '_', '-' (starting with a
// letter or digit); folders also '/' and '+'.
bool isSafe(const std::string& s, bool folder) {
    if (s.empty() || (!std::isalnum(static_cast<unsigned char>(s[0])) && !(folder && (s[0] == '/' || s[0] == '.'))))
        return false;
    for (char c : s)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-' &&
            !(folder && (c == '/' || c == '+')))
            return false;
    return true;
}

// A folder option's value, refused if Make or the shell would read a character of it.
std::filesystem::path safeFolder(const std::string& option, const std::string& dir) {
    if (dir.empty()) throw tapsim::InputError("option " + option + ": expected a folder, got \"\"");
    if (!isSafe(dir, true))
        throw tapsim::InputError("option " + option + ": \"" + dir + "\" holds a character Make or the shell would "
                                 "read (folders are limited to letters, digits and . _ - / +); use another folder");
    return dir;
}

// An option naming a folder, checked by safeFolder.
CLI::Option* addFolder(CLI::App& app, const std::string& name, std::filesystem::path& dir,
                       const std::string& description) {
    return tapsim::addParsed(app, name, [&dir, name](const std::string& text) { dir = safeFolder(name, text); },
                             description)
        ->type_name("DIR");
}

// A scene file read from `f`, with what `extends` or `variant_of` make of it.
struct NamedScene {
    std::string name;       // the scene's name: the file's stem, or <base stem>.<file stem>
    std::string where;      // for messages: the file (and base)
    nlohmann::json scene;   // the scene with its "scales"
    std::vector<std::filesystem::path> read;  // the files it was read from (the scene file, its base)
};

// `base` with `patch` applied as a JSON merge patch (RFC 7386); a base that
// extends another is refused (one level only).
nlohmann::json patched(const std::filesystem::path& f, const char* key, const std::filesystem::path& basePath,
                       nlohmann::json patch) {
    if (std::error_code ec; !std::filesystem::is_regular_file(basePath, ec))
        throw tapsim::InputError(f.string() + ": " + key + ": " + basePath.string() +
                                 " is not a scene file (no such file; paths are relative to the file's folder)");
    auto b = tapsim::readJsonFile(basePath.string());
    if (b.is_object() && (b.contains("extends") || b.contains("variant_of")))
        throw tapsim::InputError(f.string() + ": extends " + basePath.string() +
                                 ", which extends another (one level only)");
    b.merge_patch(patch);
    return b;
}

// The scenes of a scene file. One that holds "extends": "PATH" (relative to
// its folder) is that scene file with the rest of it applied as a JSON merge
// patch (RFC 7386), e.g. a variant that changes one stopping threshold. One
// that holds "variant_of": [PATH, ...] is that patch applied to each of those
// scene files, one scene each, named <their stem>.<its stem> (data/budget:
// one choice, the scenes it is measured on).
std::vector<NamedScene> readSceneFile(const std::filesystem::path& f) {
    auto j = tapsim::readJsonFile(f.string());
    const std::string stem = f.stem().string();
    if (!j.is_object() || (!j.contains("extends") && !j.contains("variant_of"))) return {{stem, f.string(), j, {f}}};
    if (j.contains("extends") && j.contains("variant_of"))
        throw tapsim::InputError(f.string() + ": extends and variant_of: give one of them");
    if (j.contains("extends")) {
        if (!j["extends"].is_string())
            throw tapsim::InputError(f.string() + ": extends: expected the path of a scene file, got " + j["extends"].dump());
        const auto base = f.parent_path() / j["extends"].get<std::string>();
        j.erase("extends");
        return {{stem, f.string(), patched(f, "extends", base, j), {f, base}}};
    }
    const auto& list = j["variant_of"];
    if (!list.is_array() || list.empty() ||
        !std::all_of(list.begin(), list.end(), [](const nlohmann::json& e) { return e.is_string(); }))
        throw tapsim::InputError(f.string() + ": variant_of: expected a list of paths of scene files, got " + list.dump());
    std::vector<NamedScene> out;
    auto patch = j;
    patch.erase("variant_of");
    // (a budget choice's "label" says what it is, for the budget's tables
    // (budget --help: table); it is no part of the scenes)
    patch.erase("label");
    for (auto e = list.begin(); e != list.end(); ++e) {
        if (std::find(list.begin(), e, *e) != e)
            throw tapsim::InputError(f.string() + ": variant_of: " + e->dump() + " is given twice");
        const auto base = f.parent_path() / e->get<std::string>();
        out.push_back({base.stem().string() + "." + stem, f.string() + " (variant of " + base.string() + ")",
                       patched(f, "variant_of", base, patch), {f, base}});
    }
    return out;
}

// The Make variable part of a scene name (figures/figures.mk: `var`).
std::string makeName(std::string s) {
    for (auto& c : s)
        if (c == '.' || c == '-') c = '_';
    return s;
}

// Every file's hash in DIR/SHA256SUMS, by file; a malformed line or a file
// listed twice is refused (which of two hashes would be the entry's?).
std::map<std::string, std::string> checksums(const std::filesystem::path& dir) {
    const auto file = dir / "SHA256SUMS";
    if (!std::filesystem::exists(file)) return {};
    return tapsim::parseChecksums(tapsim::readWholeFile(file.string()), [&](int line, const std::string& what) {
        throw tapsim::InputError(file.string() + ": line " + std::to_string(line) + ": " + what +
                                 ": restore it (git checkout -- " + file.string() + ") or rebuild the archive "
                                 "(make archive)");
    });
}

// Reading an entry checks its checksum first: one that SHA256SUMS does not
// list, or whose SHA-256 differs, is not read.
void checkEntry(const std::string& xz, const std::filesystem::path& archiveDir,
                const std::map<std::string, std::string>& sums) {
    const std::string listed = "runs/" + std::filesystem::path(xz).filename().string();
    const auto it = sums.find(listed);
    if (it == sums.end())
        throw tapsim::InputError(xz + ": not listed in " + (archiveDir / "SHA256SUMS").string() +
                                 ", so it cannot be checked: delete it (it is then simulated) or rebuild the "
                                 "archive (make archive)");
    const std::string sha256 = tapsim::sha256Hex(tapsim::readWholeFile(xz));
    if (sha256 != it->second)
        throw tapsim::InputError(xz + ": its SHA-256 is " + sha256 + ", " +
                                 (archiveDir / "SHA256SUMS").string() + " lists " + it->second +
                                 ": the entry is damaged or was changed; restore it (git checkout -- " + xz +
                                 ") or delete it (it is then simulated)");
}
// A number as the scene gives it (6 significant digits are more than any scene's xi).
std::string shortest(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
}

// The steady state of a run of `taps` taps (fit/Drift.h), as FIRST:LAST.
std::string steadyTaps(int taps) {
    const auto w = tapsim::steadyState(taps);
    return std::to_string(w.first) + ":" + std::to_string(w.last);
}

// The scenes of the scene files in `scenes` (in name order), their names
// checked: safe for Make and the shell, one Make variable name each.
std::vector<NamedScene> namedScenesIn(const std::filesystem::path& scenes) {
    if (!std::filesystem::is_directory(scenes))
        throw tapsim::InputError("option --scenes: " + scenes.string() + " is not a folder");
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(scenes))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw tapsim::InputError(scenes.string() + ": holds no scene files (*.json)");
    std::vector<NamedScene> named;
    for (const auto& f : files)
        for (auto& n : readSceneFile(f)) named.push_back(std::move(n));
    std::map<std::string, std::string> vars;  // Make variable part -> scene file
    for (const auto& n : named) {
        if (!isSafe(n.name, false))
            throw tapsim::InputError(n.where + ": the name \"" + n.name + "\" holds a character Make or the "
                                     "shell would read; scene names are letters, digits and . _ - (starting "
                                     "with a letter or digit): rename the file");
        const auto [it, fresh] = vars.emplace(makeName(n.name), n.where);
        if (!fresh)
            throw tapsim::InputError(n.where + ": its Make variable name " + makeName(n.name) + " is that of " +
                                     it->second + " (. and - become _): rename one of them");
    }
    return named;
}

// InputError unless --out-dir can be a folder and lies outside the archive.
void checkOutDir(const std::filesystem::path& outDir, const std::filesystem::path& archiveDir) {
    if (std::filesystem::exists(outDir) && !std::filesystem::is_directory(outDir))
        throw tapsim::InputError("option --out-dir: " + outDir.string() + " is a file, not a folder");
    if (archiveDir.empty()) return;
    if (!std::filesystem::is_directory(archiveDir))
        throw tapsim::InputError("option --archive-dir: " + archiveDir.string() + " is not a folder");
    // plan writes nothing into the archive, whose files are committed (its scenes/ holds files
    // of the names plan writes).
    const auto archive = std::filesystem::weakly_canonical(archiveDir), out = std::filesystem::weakly_canonical(outDir);
    if (std::mismatch(archive.begin(), archive.end(), out.begin(), out.end()).first == archive.end())
        throw tapsim::InputError("option --out-dir: " + outDir.string() + " is in the archive " + archiveDir.string() +
                                 " (option --archive-dir), whose files plan does not write; give another folder "
                                 "(build/plan)");
}

// A scene at the scale planned, and the scale's scene file.
struct Planned {
    std::string name;
    std::filesystem::path file;
    tapsim::SceneFile scene;
    int smokeTaps;  // the taps of the smoke scale: how far `make verify` re-simulates a sample
    std::string text;  // the scene file's text
};

// What plan is asked for.
struct PlanOptions {
    std::string scale, model = tapsim::kModelVersion;
    std::filesystem::path scenes, outDir, runsDir, archiveDir;
};

// A scene at the scale of `o`; every scale's scene is checked, not only the
// one planned.
Planned planScene(const NamedScene& n, const PlanOptions& o, const std::vector<NamedScene>& named) {
    const auto& scales = tapsim::kScales;
    const auto& where = n.where;
    const auto& j = n.scene;
    if (!j.is_object() || !j.contains("scales") || !j["scales"].is_object())
        throw tapsim::InputError(where + ": scales: missing (every scene file gives a patch per scale: "
                                 "\"scales\": {\"smoke\": {...}, \"quick\": {...}, \"paper\": {...}})");
    for (const auto& [name, patch] : j["scales"].items())
        if (std::find(scales.begin(), scales.end(), name) == scales.end())
            throw tapsim::InputError(where + ": scales." + name + ": unknown scale (expected smoke, quick and paper)");
    auto base = j;
    base.erase("scales");
    Planned p{n.name, o.outDir / (n.name + ".json"), {}, 0, ""};
    int smokeTaps = 0;
    for (const auto& s : scales) {
        const std::string at = where + " (scale " + s + ")";
        if (!j["scales"].contains(s) || !j["scales"][s].is_object())
            throw tapsim::InputError(where + ": scales." + s +
                                     ": missing (every scene file gives a patch per scale, an object)");
        auto scaled = base;
        scaled.merge_patch(j["scales"][s]);
        if (!scaled.contains("model")) scaled["model"] = o.model;
        const std::string t = scaled.dump(2) + "\n";
        tapsim::SceneFile sc = tapsim::parseScene(t, at);
        tapsim::readAnalysisSettings(sc.analysis, at);  // refuse bad settings now, not mid-way
        if (s == "smoke") smokeTaps = sc.taps;
        if (s == o.scale) {
            p.text = t;
            p.scene = std::move(sc);
        }
    }
    for (const auto& other : named)
        for (const auto& r : other.read)
            if (tapsim::sameFile(p.file.string(), r.string()))
                throw tapsim::InputError("option --out-dir: " + o.outDir.string() + " would receive " +
                                         p.file.string() + ", which is the scene file " + r.string() +
                                         " that plan reads; give another folder (build/plan)");
    p.smokeTaps = std::min(p.scene.taps, smokeTaps);
    return p;
}

// The lists of plan.mk that gather every scene's, as the scenes are written.
struct PlanTotals {
    int total = 0;  // runs, numbered k/total in the progress lines
    int k = 0, archived = 0;
    std::string allScenes, allRuns, allAnalyses, allEntries, sample, all;
    std::set<std::string> runRules;                 // run files whose rule is written (scenes may share runs)
    std::map<std::string, std::string> analysedBy;  // analysis file -> the scene that plans it
};

// A scene's variables of plan.mk.
void writeSceneVariables(std::ostream& mk, const Planned& p) {
    const auto& scene = p.scene;
    const std::string var = makeName(p.name);
    mk << "# " << p.name << "\n" << "SCENE_" << var << " := " << p.file.string()
       << "\nTAPS_" << var << " := " << scene.taps << "\nDISKS_" << var << " := " << scene.N
       << "\nSTEADY_" << var << " := " << steadyTaps(scene.taps)
       << "\nXI_PERCENT_" << var << " :="
       << (scene.intensity.size() == 1 ? " " + shortest(100 * scene.intensity[0].xi) : "")
       << "\nSWITCH_" << var << " :="
       << (scene.intensity.size() > 1 ? " " + std::to_string(scene.intensity[1].fromTap - 1) : "")
       << "\nMODEL_" << var << " := " << scene.model << "\nOBSERVABLES_" << var << " :=";
    for (const auto& obs : tapsim::readAnalysisSettings(scene.analysis, p.file.string()).observables) mk << " " << obs;
    mk << "\n";
}

// Run r of a scene: the rules of its run file (once for scenes that share
// it), its analysis and its entry, and of its archived entry if there is
// one; its input of the figures into `inputs`, its entry into `entries`.
void writeRunRules(std::ostream& mk, std::ostream& rules, std::ostream& inputs, std::ostream& entries,
                   const Planned& p, int r, const PlanOptions& o, const std::map<std::string, std::string>& sums,
                   PlanTotals& t) {
    const auto& scene = p.scene;
    const std::string hash = tapsim::runName(scene, r), entry = hash + "." + tapsim::analysisName(hash, scene.analysis);
    const std::string run = (o.runsDir / (hash + ".db")).string();
    const std::string analysis = (o.runsDir / (entry + ".db")).string();
    if (const auto [it, fresh] = t.analysedBy.emplace(analysis, p.name); !fresh && it->second != p.name)
        throw tapsim::InputError("scenes " + it->second + " and " + p.name + " are one scene (the same "
                                 "simulation and analysis, so the same run and analysis files): remove one of them");
    const std::string work = "$(ARCHIVE_WORK)/" + entry + ".db";
    const std::string label = "[" + std::to_string(++t.k) + "/" + std::to_string(t.total) + "] " + p.name + " run " +
                              std::to_string(r + 1) + "/" + std::to_string(scene.runs);
    const std::string tools = "$(call simulation_tools," + scene.model + ")", sceneFile = p.file.string();
    if (t.runRules.insert(run).second) {
        rules << run << ": | " << tools << "\n\t$(call simulate," << sceneFile << "," << r << ",$@," << label << ","
              << scene.model << ")\n";
        t.allRuns += " \\\n  " + run;
    }
    rules << analysis << ": | " << run << " $(ANALYSIS_TOOLS)\n\t$(call analyse_run," << sceneFile << "," << run
          << ",$@," << label << ")\n"
          << work << ": | " << analysis << " $(ARCHIVE_TOOLS)\n\t$(call pack_run," << sceneFile << "," << run << ","
          << analysis << ",$@," << makeName(p.name) << "," << r << "," << label << ")\n";
    t.allAnalyses += " \\\n  " + analysis;
    entries << " \\\n  " << work;
    const std::string xz = (o.archiveDir / "runs" / (entry + ".db.xz")).string();
    if (o.archiveDir.empty() || !std::filesystem::exists(xz)) {
        inputs << " \\\n  " << work;
        return;
    }
    checkEntry(xz, o.archiveDir, sums);
    ++t.archived;
    const std::string unpacked = "$(ARCHIVE_UNPACKED)/" + entry + ".db";
    inputs << " \\\n  " << unpacked;
    rules << unpacked << ": " << xz << "\n\t$(call unpack,$<,$@)\n"
          << "verify-" << hash << ": " << xz << " | " << tools << " $(ANALYSIS_TOOLS) $(ARCHIVE_TOOLS)"
          << "\n\t$(call verify_run," << xz << "," << r << ",$(VERIFY_TAPS_" << hash << ")," << label << ","
          << scene.model << ")\n";
    t.all += " verify-" + hash;
    mk << "VERIFY_TAPS_" << hash << " = $(if $(filter all,$(VERIFY)),"
       << scene.taps << "," << p.smokeTaps << ")\n";
    if (r == 0) t.sample += " verify-" + hash;
}

// plan.mk: each scene's variables and rules, then the lists of all.
std::string planFragment(const std::vector<Planned>& planned, const PlanOptions& o, PlanTotals& t) {
    std::ostringstream mk;
    mk << "# Generated by plan from " << o.scenes.string() << " for SCALE = " << o.scale << " (model " << o.model
       << " unless a scene names another). Do not edit.\n\n";
    const auto sums = o.archiveDir.empty() ? std::map<std::string, std::string>{} : checksums(o.archiveDir);
    for (const auto& p : planned) {
        const std::string var = makeName(p.name);
        writeSceneVariables(mk, p);
        std::ostringstream inputs, entries, rules;
        for (int r = 0; r < p.scene.runs; ++r) writeRunRules(mk, rules, inputs, entries, p, r, o, sums, t);
        mk << "RUNS_" << var << " :=" << inputs.str() << "\nENTRIES_" << var << " :=" << entries.str() << "\n"
           << rules.str() << "\n";
        t.allScenes += " " + p.name;
        t.allEntries += " $(ENTRIES_" + var + ")";
    }
    mk << "FREE_VOLUME_BIN_WIDTH := " << tapsim::kFreeVolumeBinWidth << "\n";  // engine/analysis/FreeVolumes.h
    mk << "PLANNED_SCENES :=" << t.allScenes << "\nPLANNED_RUNS :=" << t.allRuns << "\nPLANNED_ANALYSES :="
       << t.allAnalyses << "\nPLANNED_ENTRIES :=" << t.allEntries << "\nARCHIVED_RUNS := " << t.archived
       << "\nVERIFY_SAMPLE :=" << t.sample << "\nVERIFY_ALL :=" << t.all << "\n.PHONY:" << t.all << "\n";
    return mk.str();
}
}  // namespace

int main(int argc, char** argv) {
    return tapsim::runMain("plan", [&] {
        CLI::App app{kAbout, "plan"};
        app.footer(kExit);
        PlanOptions o;
        app.add_option("--scale", o.scale, "smoke, quick or paper")->type_name("NAME")->required();
        addFolder(app, "--scenes", o.scenes, "folder of scene files (data/scenes)")->required();
        addFolder(app, "--out-dir", o.outDir, "where the scale's scenes and plan.mk go")->required();
        addFolder(app, "--runs-dir", o.runsDir, "where run files live (data/runs)")->required();
        addFolder(app, "--archive-dir", o.archiveDir, "the archive of this scale (data/archive for paper)");
        app.add_option("--model", o.model,
                       "the model version of the scenes that do not name one\n"
                       "with their key \"model\" (default: the engine's current\n"
                       "one); written into each scale's scene file")
            ->type_name("VERSION");
        tapsim::parseOptions(app, argc, argv);
        tapsim::checkModelOption(o.model);
        if (std::find(tapsim::kScales.begin(), tapsim::kScales.end(), o.scale) == tapsim::kScales.end())
            throw tapsim::InputError("option --scale: expected smoke, quick or paper, got \"" + o.scale + "\"");
        const auto named = namedScenesIn(o.scenes);
        checkOutDir(o.outDir, o.archiveDir);
        // What plan writes, once every scene is checked: the scale's scene
        // files whose text changed, then plan.mk.
        std::vector<std::pair<std::string, std::string>> writes;
        std::vector<Planned> planned;
        PlanTotals totals;
        for (const auto& n : named) {
            auto p = planScene(n, o, named);
            if (!std::filesystem::exists(p.file) || tapsim::readWholeFile(p.file.string()) != p.text)
                writes.emplace_back(p.file.string(), p.text);
            totals.total += p.scene.runs;
            planned.push_back(std::move(p));
        }
        writes.emplace_back((o.outDir / "plan.mk").string(), planFragment(planned, o, totals));
        if (std::error_code ec; !std::filesystem::create_directories(o.outDir, ec) && ec)
            throw tapsim::InputError("option --out-dir: cannot create the folder " + o.outDir.string() + ": " +
                                     ec.message());
        tapsim::writeFilesAtomically(writes);
        return 0;
    });
}
