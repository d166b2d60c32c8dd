// Regression tests of issue 16 (bad input and faults): each case names the
// defect it keeps fixed. Bad input is refused with an InputError naming the
// file and key; causes outside the input are not blamed on it.
#include <doctest/doctest.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>
#include <sys/resource.h>

#include <sqlite3.h>

#include "AtomicFile.h"
#include "Errors.h"
#include "Grains.h"
#include "Random.h"
#include "RunDriver.h"
#include "RunFile.h"
#include "SceneFile.h"
#include "TapCycle.h"
#include "SceneError.h"

using namespace tapsim;

namespace {
const std::string kGolden = TAPSIM_TEST_DATA "/golden_scene.json";
const std::string kDataReadme = TAPSIM_TEST_DATA "/../../data/README.md";

std::string scratch(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "tapsim-bad-input-test";
    std::filesystem::create_directories(dir);
    const std::string p = (dir / (name + ".db")).string();
    for (const char* suffix : {"", ".tmp", ".tmp-journal", "-journal"}) std::remove((p + suffix).c_str());
    return p;
}

// The golden scene with each `from` replaced by its `to` (which must occur).
std::string golden(std::initializer_list<std::pair<std::string, std::string>> edits) {
    std::string s = readWholeFile(kGolden);
    for (const auto& [from, to] : edits) {
        const auto at = s.find(from);
        REQUIRE(at != std::string::npos);
        s.replace(at, from.size(), to);
    }
    return s;
}
std::string golden(const std::string& from, const std::string& to) { return golden({{from, to}}); }


bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A run of the golden scene up to tap `until`.
void makeRun(const std::string& path, int until) {
    const SceneFile scene = readScene(kGolden);
    const auto seed = runSeed(scene.seed, 0);
    auto file = RunFile::create(path, scene, 0, seed);
    DiskSet disks;
    for (int t = -1; t <= until; ++t) file.appendTap(runTap(disks, scene, seed, t), disks);
    file.publish();
}

void sql(const std::string& path, const std::string& statement) {
    sqlite3* db = nullptr;
    REQUIRE(sqlite3_open(path.c_str(), &db) == SQLITE_OK);
    const int rc = sqlite3_exec(db, statement.c_str(), nullptr, nullptr, nullptr);
    sqlite3_close(db);
    REQUIRE(rc == SQLITE_OK);
}

// The message of the InputError that reading the run's state, or opening
// it, throws ("" if none).
std::string stateError(const std::string& path) {
    try {
        RunFile f(path);
        f.stateDisks();
        for (int t : f.keptTaps()) f.snapshot(t);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// A damaged copy of a good run: `statement` applied to it.
std::string damaged(const std::string& name, const std::string& statement) {
    static const std::string good = [] {
        const std::string p = scratch("good");
        makeRun(p, 2);
        return p;
    }();
    const std::string p = scratch(name);
    std::filesystem::copy_file(good, p);
    sql(p, statement);
    return p;
}
}  // namespace

TEST_CASE("F5: deeply nested JSON is refused by name, without a crash") {
    const std::string deep = std::string(100'000, '[') + std::string(100'000, ']');
    CHECK(contains(sceneError(golden("\"N\": 40", "\"N\": 40, \"analysis\": {\"x\": " + deep + "}")),
                   "s.json: analysis.x[0][0]"));
    CHECK(contains(sceneError(deep), "nested deeper than 64 levels"));
    // 64 levels are allowed (the reader's limit, not the scene's keys, decides).
    const std::string ok = std::string(63, '[') + std::string(63, ']');
    CHECK(contains(sceneError(golden("\"N\": 40", "\"N\": 40, \"colour\": " + ok)), "colour: unknown key"));
}

TEST_CASE("F20: a JSON input over 1 MiB is refused before it is parsed") {
    const std::string huge = golden("golden scene", std::string(2'000'000, 'x'));
    CHECK(contains(sceneError(huge), "s.json: " + std::to_string(huge.size()) + " bytes, more than the 1048576"));
}

TEST_CASE("F11: a number beyond the doubles is named by file and key") {
    CHECK(contains(sceneError(golden("\"v0\": 0.02", "\"v0\": 1e309")),
                   "s.json: grains.v0: the number 1e309 is beyond the range of a double"));
    CHECK(contains(sceneError(golden("\"xi\": 0.005", "\"xi\": -1e400")), "s.json: intensity[1].xi: the number"));
    CHECK(contains(sceneError(golden("\"seed\": 20061302", "\"seed\": 18446744073709551615")),
                   "seed: expected an integer in [0, 9007199254740992], got 18446744073709551615"));
}

TEST_CASE("F18: a key given twice is refused") {
    CHECK(contains(sceneError(golden("\"mu\": 0.4", "\"mu\": 0.4, \"mu\": 0.9")), "s.json: grains.mu: duplicate key"));
    CHECK(contains(sceneError(golden("\"xi\": 0.005}", "\"xi\": 0.005, \"xi\": 0.5}")),
                   "intensity[1].xi: duplicate key"));
}

TEST_CASE("F19: the documented ranges of the stopping thresholds are the ones enforced") {
    const std::string readme = readWholeFile(kDataReadme);
    // key, what else the scene needs for it to apply
    const std::pair<std::string, std::string> keys[] = {
        {"energy_translational", ""},
        {"energy_rotational", ""},
        {"tau_tr", "\"tau_tr_reading\": \"fixed\", "},
        {"net_span", ""},
        {"zeno_span", "MODEL2"},
    };
    for (const auto& [key, needs] : keys) {
        std::smatch m;
        const std::regex row("\\| `stopping\\." + key + "` \\| \\[([0-9e.-]+), 1\\]");
        REQUIRE_MESSAGE(std::regex_search(readme, m, row), "data/README.md documents no closed range for ", key);
        const std::string lo = m[1];
        auto scene = [&, key = key, needs = needs](const std::string& value) {
            const bool model2 = needs == "MODEL2";
            return golden("\"N\": 40", std::string("\"N\": 40, ") + (model2 ? "\"model\": \"tapsim-model-2\", " : "") +
                                           "\"stopping\": {" + (model2 ? "" : needs) + "\"" + key + "\": " + value + "}");
        };
        INFO(key);
        CHECK(sceneError(scene(lo)).empty());
        CHECK(contains(sceneError(scene(std::to_string(std::stod(lo) * 0.5))),
                       "stopping." + key + ": expected a number in [" + lo + ", 1]"));
    }
}

TEST_CASE("the kick's distribution: uniform or gaussian, under the current model only") {
    CHECK(parseScene(golden("\"N\": 40", "\"N\": 40, \"kick\": \"gaussian\""), "k.json").kick ==
          KickDistribution::Gaussian);
    CHECK(parseScene(golden("\"N\": 40", "\"N\": 40, \"kick\": \"uniform\""), "k.json").kick ==
          KickDistribution::Uniform);
    CHECK(contains(sceneError(golden("\"N\": 40", "\"N\": 40, \"kick\": \"triangular\"")), "s.json: kick:"));
    CHECK(contains(sceneError(golden("\"N\": 40", "\"N\": 40, \"model\": \"tapsim-model-3\", \"kick\": \"gaussian\"")),
                   "kick: is a key of tapsim-model-4, not of tapsim-model-3"));
}

TEST_CASE("F6: eps0 = 0 (perfectly plastic above v0) settles to a finite packing") {
    Grains g;
    g.eps0 = 0;
    // bodies that separate by roundoff get no impulse (it used to be NaN)
    const Kick k = collideWithImmovable(g, {0, 1}, {0.3, 4.6e-16}, 2.0, Body::homogeneous(1, 0.00892));
    CHECK(k.dv1.x == 0.0);
    CHECK(k.dv1.y == 0.0);
    CHECK(k.dw1 == 0.0);
    const Kick p = collideDisks(g, {1, 0}, {1e-16, 0.2}, 0, Body::homogeneous(1, 0.00892), {0, 0}, 1, Body::homogeneous(1, 0.00892));
    CHECK((p.dv1.x == 0.0 && p.dv2.y == 0.0 && p.dw1 == 0.0));
    for (const std::string eps0 : {"0", "1e-300"}) {
        const SceneFile scene = parseScene(golden("\"eps0\": 0.6", "\"eps0\": " + eps0), "eps0.json");
        DiskSet disks;
        for (int t = -1; t <= 2; ++t) {
            const TapRecord r = runTap(disks, scene, 1, t);
            CHECK(std::isfinite(r.comHeight));
            for (const auto& q : disks.position) REQUIRE((std::isfinite(q.x) && std::isfinite(q.y)));
        }
    }
}

TEST_CASE("F7: boxes and Zeno memories the engine cannot hold are refused up front, naming the key") {
    CHECK(contains(sceneError(golden("\"fill_height\": 0.15", "\"fill_height\": 1e6")),
                   "s.json: box: box.width / d x box.fill_height / d = "));
    CHECK(contains(sceneError(golden({{"\"d\": 0.01784", "\"d\": 1e-6"}, {"\"width\": 0.2", "\"width\": 1e6"}})),
                   "more than the 10^7 the engine's cell grids may take"));
    CHECK(contains(sceneError(golden({{"\"N\": 40", "\"N\": 200000, \"stopping\": {\"net_collisions\": 1000}"},
                                      {"\"fill_height\": 0.15", "\"fill_height\": 2000"}})),
                   "s.json: stopping.net_collisions: N x net_collisions = 200000 x 1000"));
    // a past model's scene is read (not simulated), its own keys still checked
    CHECK(contains(sceneError(golden("\"N\": 40", "\"N\": 40, \"model\": \"tapsim-model-2\", "
                                                "\"stopping\": {\"zeno_collisions\": 1}")),
                   "s.json: stopping.zeno_collisions: expected an integer in [2, 1000]"));
}

TEST_CASE("F8: a damaged stored state or snapshot is refused when read, naming what is wrong") {
    CHECK(stateError(damaged("intact", "SELECT 1")).empty());
    CHECK(contains(stateError(damaged("short", "UPDATE state SET positions = substr(positions, 1, 160)")),
                   "state (tap 2): 10 disks stored, the scene has N = 40"));
    CHECK(contains(stateError(damaged("nan", "UPDATE state SET positions = x'000000000000F87F' || substr(positions, 9)")),
                   "disk 0 at (nan, "));
    CHECK(contains(stateError(damaged("outside", "UPDATE state SET positions = x'0000000000002440' || substr(positions, 9)")),
                   "disk 0 at (10, "));
    CHECK(contains(stateError(damaged("overlap", "UPDATE state SET positions = substr(positions, 1, 16) || "
                                                 "substr(positions, 1, 16) || substr(positions, 33)")),
                   "overlap by 1 d (more than the 1.0000000000000001e-09 d allowed)"));
    CHECK(contains(stateError(damaged("ahead", "UPDATE state SET tap = 7")),
                   "its state is tap 7 but its taps table ends at 2"));
    CHECK(contains(stateError(damaged("snapshot", "UPDATE snapshots SET positions = x'000000000000F0FF' || "
                                                  "substr(positions, 9) WHERE tap = 2")),
                   "snapshot of tap 2: disk 0 at (-inf, "));
}

TEST_CASE("F12: damaged run keys and tables are refused, not misread") {
    CHECK(contains(stateError(damaged("index", "UPDATE run SET value = 'abc' WHERE key = 'run_index'")),
                   "run key run_index: expected a decimal integer in [0, 99999], got \"abc\""));
    CHECK(contains(stateError(damaged("seed", "UPDATE run SET value = '-5x' WHERE key = 'seed'")),
                   "run key seed: expected a decimal integer"));
    CHECK(contains(stateError(damaged("other-seed", "UPDATE run SET value = '12345' WHERE key = 'seed'")),
                   "run key seed = 12345 is not the seed of run 0 of its stored scene"));
    CHECK(contains(stateError(damaged("no-taps", "DROP TABLE taps")), "no such table: taps"));
}

TEST_CASE("F17: a write that fails for want of space says so and leaves no half-made run") {
    const std::string path = scratch("full");
    const SceneFile scene = readScene(kGolden);
    rlimit old{};
    REQUIRE(getrlimit(RLIMIT_FSIZE, &old) == 0);
    auto* oldHandler = std::signal(SIGXFSZ, SIG_IGN);  // writes past the limit fail with EFBIG instead
    rlimit small = old;
    small.rlim_cur = 12 * 1024;  // the schema fits, the first taps do not
    REQUIRE(setrlimit(RLIMIT_FSIZE, &small) == 0);
    std::string message;
    bool inputError = false;
    try {
        auto file = RunFile::create(path, scene, 0, runSeed(scene.seed, 0));
        DiskSet disks;
        for (int t = -1; t <= 4; ++t) file.appendTap(runTap(disks, scene, runSeed(scene.seed, 0), t), disks);
    } catch (const InputError& e) {
        inputError = true;
        message = e.what();
    } catch (const std::exception& e) {
        message = e.what();
    }
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, oldHandler);
    INFO(message);
    CHECK_FALSE(inputError);
    CHECK(contains(message, "a full disk, a file size limit or a failing device"));
    CHECK_FALSE(contains(message, "is it a tapsim run file"));
    CHECK_FALSE(contains(message, "cannot rollback"));
    CHECK_FALSE(std::filesystem::exists(path));
}

TEST_CASE("Two processes appending taps to one run: the second stops, writes nothing and says why") {
    const std::string path = scratch("two-writers");
    makeRun(path, 0);
    RunFile first(path), second(path);
    DiskSet a = first.stateDisks(), b = second.stateDisks();
    first.appendTap(runTap(a, first.scene(), first.seed(), 1), a);
    const std::string before = first.resultsDigest();
    std::string message;
    try {
        second.appendTap(runTap(b, second.scene(), second.seed(), 1), b);
    } catch (const InputError& e) {
        message = e.what();
    }
    CHECK(contains(message, "another process is adding taps to this run (its last tap is now 1, this process "
                            "made tap 1); this one stopped and wrote nothing"));
    CHECK(first.resultsDigest() == before);
    CHECK(first.lastTap() == 1);
}

TEST_CASE("Two settles of one run: the second is refused while the first creates it; a stale .tmp is replaced") {
    const std::string path = scratch("two-settles");
    const SceneFile scene = readScene(kGolden);
    const auto seed = runSeed(scene.seed, 0);
    auto first = RunFile::create(path, scene, 0, seed);
    std::string message;
    try {
        RunFile::create(path, scene, 0, seed);
    } catch (const InputError& e) {
        message = e.what();
    }
    CHECK(contains(message, "another settle is creating this run"));
    DiskSet disks;
    first.appendTap(runTap(disks, scene, seed, -1), disks);
    first.publish();
    CHECK(RunFile(path).lastTap() == -1);
    CHECK_FALSE(std::filesystem::exists(path + ".tmp-journal"));

    const std::string other = scratch("stale-tmp");
    writeFileAtomically(other + ".tmp", "left by a settle that was killed");
    auto again = RunFile::create(other, scene, 0, seed);
    again.appendTap(runTap(disks, scene, seed, -1), disks);
    again.publish();
    CHECK(RunFile(other).lastTap() == -1);
}
