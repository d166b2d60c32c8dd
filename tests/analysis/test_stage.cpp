// The analyse stage on run files: selective observables, identical tables
// on rerun, only its own tables replaced, and bad input refused with exit
// status 2 leaving the file byte for byte as it was.
#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <sys/wait.h>

#include <sqlite3.h>

#include "AnalysisStore.h"
#include "AtomicFile.h"
#include "Random.h"
#include "RunDriver.h"
#include "RunFile.h"
#include "SceneFile.h"

using namespace tapsim;

namespace {
const std::string kAnalyse = TAPSIM_BIN "/analyse";

std::string sceneText(const std::string& keep, const std::string& analysis = "") {
    return R"({"grains": {"eps0": 0.6, "mu": 0.4, "beta0": 0.5, "v0": 0.02}, "N": 300, "d": 0.01784,
      "box": {"width": 0.35, "fill_height": 0.5}, "intensity": [{"from_tap": 0, "xi": 0.03}],
      "taps": 3, "seed": 7, "keep_positions": )" + keep + (analysis.empty() ? "" : ", \"analysis\": " + analysis) + "}";
}

// A run of taps -1 .. 3; the scene file is written beside it.
std::string makeRun(const std::string& name, const std::string& keep) {
    const std::string path = "analysis_test_" + name + ".db";
    std::remove(path.c_str());
    writeFileAtomically(path + ".json", sceneText(keep));
    const SceneFile scene = readScene(path + ".json");
    const auto seed = runSeed(scene.seed, 0);
    auto file = RunFile::create(path, scene, 0, seed);
    DiskSet disks;
    for (int t = -1; t <= 3; ++t) file.appendTap(runTap(disks, scene, seed, t), disks);
    file.publish();
    return path;
}

int analyse(const std::string& args) {
    const int status = std::system((kAnalyse + " " + args + " 2>analysis_test_stderr.txt").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string lastError() { return readWholeFile("analysis_test_stderr.txt"); }

std::string copyOf(const std::string& from, const std::string& to) {
    writeFileAtomically(to, readWholeFile(from));
    return to;
}

std::vector<std::string> tables(const std::string& path) {
    sqlite3* db = nullptr;
    sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(db, "SELECT name FROM sqlite_master WHERE type = 'table' AND name LIKE 'analysis%' ORDER BY name",
                       -1, &s, nullptr);
    std::vector<std::string> names;
    while (sqlite3_step(s) == SQLITE_ROW) names.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(s, 0)));
    sqlite3_finalize(s);
    sqlite3_close(db);
    return names;
}
}  // namespace

TEST_CASE("analyse computes only what it is asked, and a rerun gives identical tables") {
    const std::string run = makeRun("select", "[0, 1, 2, 3]");
    const std::string engine = RunFile(run).resultsDigest();
    REQUIRE(analyse(run + " --observables rho,contacts") == 0);
    CHECK(tables(run) == std::vector<std::string>{"analysis_contacts", "analysis_rho", "analysis_settings"});
    const std::string first = analysisDigest(run);
    REQUIRE(analyse(run + " --observables contacts,rho") == 0);
    CHECK(analysisDigest(run) == first);

    REQUIRE(analyse(run) == 0);  // all six
    CHECK(tables(run).size() == 9);  // 8 tables of the six observables and the settings
    const std::string all = analysisDigest(run);
    CHECK(all != first);
    const std::string copy = copyOf(run, "analysis_test_copy.db");
    REQUIRE(analyse(copy) == 0);
    CHECK(analysisDigest(copy) == all);
    REQUIRE(analyse(run) == 0);
    CHECK(analysisDigest(run) == all);
    CHECK(RunFile(run).resultsDigest() == engine);  // the engine's tables are never touched

    // Other cutoffs replace the contacts tables only.
    writeFileAtomically("analysis_test_other.json",
                        sceneText("[0, 1, 2, 3]", R"({"contacts": {"cutoffs": [1.01, 1.1]}})"));
    REQUIRE(analyse(run + " --scene analysis_test_other.json --observables contacts") == 0);
    CHECK(analysisDigest(run) != all);
    REQUIRE(analyse(run + " --observables contacts") == 0);  // back to the defaults
    CHECK(analysisDigest(run) == all);
}

TEST_CASE("bad input: exit status 2, a message naming what is wrong, the file left as it was") {
    const std::string run = makeRun("bad", "[0, 3]");
    REQUIRE(analyse(run) == 0);
    const std::string bytes = readWholeFile(run);

    CHECK(analyse(run + " --observables rho,density") == 2);
    CHECK(lastError().find("unknown observable \"density\"") != std::string::npos);
    writeFileAtomically("analysis_test_badkey.json", sceneText("[0, 3]", R"({"window": {"wall_margn": 2}})"));
    CHECK(analyse(run + " --scene analysis_test_badkey.json") == 2);
    CHECK(lastError().find("analysis.window.wall_margn: unknown key") != std::string::npos);
    writeFileAtomically("analysis_test_range.json", sceneText("[0, 3]", R"({"contacts": {"cutoffs": [1.04, 1.2]}})"));
    CHECK(analyse(run + " --scene analysis_test_range.json") == 2);
    CHECK(lastError().find("analysis.contacts.cutoffs") != std::string::npos);
    writeFileAtomically("analysis_test_other_scene.json", sceneText("[0, 2]"));
    CHECK(analyse(run + " --scene analysis_test_other_scene.json") == 2);
    CHECK(lastError().find("is not the scene of") != std::string::npos);
    writeFileAtomically("analysis_test_deep.json", sceneText("[0, 3]", R"({"window": {"floor_margin": 40}})"));
    CHECK(analyse(run + " --scene analysis_test_deep.json") == 2);
    CHECK(lastError().find("bulk window is empty") != std::string::npos);
    CHECK(readWholeFile(run) == bytes);

    const std::string bare = makeRun("bare", "[]");
    const std::string bareBytes = readWholeFile(bare);
    CHECK(analyse(bare + " --observables rho") == 2);
    CHECK(lastError().find("keeps no positions") != std::string::npos);
    CHECK(readWholeFile(bare) == bareBytes);
    REQUIRE(analyse(bare + " --observables mobility") == 0);  // needs no positions
    CHECK(tables(bare) == std::vector<std::string>{"analysis_mobility", "analysis_settings"});

    writeFileAtomically("analysis_test_garbage.db", std::string(4096, 'x'));
    CHECK(analyse("analysis_test_garbage.db") == 2);
    CHECK(readWholeFile("analysis_test_garbage.db") == std::string(4096, 'x'));
}

TEST_CASE("a write that fails half-way leaves the old tables") {
    const std::string run = makeRun("rollback", "[0, 3]");
    REQUIRE(analyse(run) == 0);
    const std::string before = analysisDigest(run);
    AnalysisSettings s = readAnalysisSettings(nlohmann::json::object(), "defaults");
    std::vector<TapAnalysis> taps(1);  // rho asked for, but the tap carries none: the insert throws
    CHECK_THROWS(writeAnalysisTables(run, s, taps, {{0, 0.1}}, 300));
    CHECK(analysisDigest(run) == before);
}
