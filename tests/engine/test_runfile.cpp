// Run files: determinism (same scene and seed, same bytes), resuming gives
// the results of an uninterrupted run, the golden digest pins the physics,
// scenes with bad keys are refused with the key named.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "AtomicFile.h"
#include "Errors.h"
#include "ModelVersion.h"
#include "Random.h"
#include "RunDriver.h"
#include "RunFile.h"
#include "SceneFile.h"
#include "SceneError.h"
#include "Sha256.h"
#include "Sqlite.h"

using namespace tapsim;

namespace {
const std::string kGolden = TAPSIM_TEST_DATA "/golden_scene.json";
const std::string kMixture = TAPSIM_TEST_DATA "/golden_mixture.json";

// A fresh path in the system's temporary folder (tests never write into the tree).
std::string scratch(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "tapsim-runfile-test";
    std::filesystem::create_directories(dir);
    const std::string p = (dir / (name + ".db")).string();
    std::remove(p.c_str());
    return p;
}

// settle (taps -1, 0) then taps 1..until, in one process.
std::string makeRun(const std::string& path, int until, int runIndex = 0,
                    const std::string& model = kModelVersion, const std::string& sceneFile = kGolden) {
    const SceneFile scene = readScene(sceneFile, model);
    const auto seed = runSeed(scene.seed, static_cast<std::uint64_t>(runIndex));
    auto file = RunFile::create(path, scene, runIndex, seed);
    DiskSet disks;
    for (int t = -1; t <= until; ++t) file.appendTap(runTap(disks, scene, seed, t), disks);
    file.publish();
    return file.resultsDigest();
}

void extendRun(const std::string& path, int until) {
    RunFile file(path);
    DiskSet disks = file.stateDisks();
    for (int t = file.lastTap() + 1; t <= until; ++t)
        file.appendTap(runTap(disks, file.scene(), file.seed(), t), disks);
}

}  // namespace

TEST_CASE("the golden scene's results digest is pinned (a change of physics needs a new model version)") {
    const std::string digest = makeRun(scratch("golden"), 4);
    std::printf("golden digest %s (model %s)\n", digest.c_str(), kModelVersion);
    CHECK(std::string(kModelVersion) == "tapsim-model-4");
    CHECK(digest == "b4a092d4ce965e598646d360b2da6ac13cc998cb6bf767f7440630890577cf38");
}

TEST_CASE("a mixture between periodic sides on a rough floor: its own golden digest, its bodies kept, resumed exactly") {
    const std::string path = scratch("mixture");
    const std::string digest = makeRun(path, 4, 0, kModelVersion, kMixture);
    std::printf("golden mixture digest %s\n", digest.c_str());
    CHECK(digest == makeRun(scratch("mixture-again"), 4, 0, kModelVersion, kMixture));
    CHECK(digest == "1e8dc4d411cb54649d3bb2ff616bb979884309d213d780b0712c0c20d7821832");
    RunFile f(path);
    const Packing p = f.packing(f.snapshot(4));
    CHECK(p.size() == 40);
    CHECK(p.geometry.periodic());
    CHECK(p.geometry.floorDisks.size() == 7);  // round(0.2 / 0.0267) = 7
    int large = 0;
    for (int i = 0; i < p.size(); ++i) {
        CHECK(p.radius(i) == 0.5 * f.scene().sizes.species[p.species[i]].d);
        large += p.species[i];
    }
    CHECK(large == 20);
    const std::string resumed = scratch("mixture-resumed");
    makeRun(resumed, 1, 0, kModelVersion, kMixture);
    extendRun(resumed, 4);
    CHECK(RunFile(resumed).resultsDigest() == digest);
    // the bodies are part of the results: a changed radius changes the digest
    Database db(resumed, Database::Mode::ReadWrite);
    db.exec("UPDATE bodies SET mass = mass * 2 WHERE disk = 3");
    CHECK(RunFile(resumed).resultsDigest() != digest);
}

TEST_CASE("frames of a tap: positions at fixed spans of time from the kick to rest; they change nothing of the run") {
    std::string text = readWholeFile(kGolden);
    text.replace(text.find("\"taps\": 4,"), 10, "\"taps\": 4, \"frames\": {\"tap\": 2, \"every\": 0.02},");
    const SceneFile framed = parseScene(text, "framed.json"), plain = readScene(kGolden);
    const auto seed = runSeed(plain.seed, 0);
    auto run = [&](const SceneFile& scene, const std::string& name) {
        auto file = RunFile::create(scratch(name), scene, 0, seed);
        DiskSet disks;
        for (int t = -1; t <= 4; ++t) file.appendTap(runTap(disks, scene, seed, t), disks);
        file.publish();
        return file;
    };
    const RunFile a = run(framed, "framed"), b = run(plain, "plain");
    Database da(a.path(), Database::Mode::ReadOnly), db(b.path(), Database::Mode::ReadOnly);
    for (const char* sql : {"SELECT * FROM taps ORDER BY tap", "SELECT * FROM state", "SELECT * FROM snapshots ORDER BY tap"}) {
        Statement x(da.get(), sql, a.path()), y(db.get(), sql, b.path());
        Sha256 hx, hy;
        hashRows(hx, x.get());
        hashRows(hy, y.get());
        CHECK(hx.hexDigest() == hy.hexDigest());
    }
    const Frames f = a.frames();
    REQUIRE(f.time.size() > 10);
    CHECK(b.frames().time.empty());
    for (std::size_t k = 0; k + 1 < f.time.size(); ++k) CHECK(f.time[k] == static_cast<double>(k) * 0.02);
    CHECK(f.time.back() >= f.time[f.time.size() - 2]);
    // the last frame: the packing at rest; the first: the dilated, kicked pile
    CHECK(encodePositions(f.positions.back()) == encodePositions(a.snapshot(2)));
    CHECK(encodePositions(f.positions.front()) != encodePositions(f.positions.back()));
}

TEST_CASE("run files of past model versions are read as they were made, and refused for simulation") {
    // The golden scene, taps 0..4, made by the engines of the past versions'
    // commit (make engine MODEL=...), with the digests pinned when each was current.
    const struct {
        const char* file;
        const char* model;
        const char* digest;
    } past[] = {{"golden-model-2.db", "tapsim-model-2", "55a30e056a63c52c5be1d1585e3c8c81050bf26b0fcd1c196ac8f40008ca0060"},
                {"golden-model-3.db", "tapsim-model-3", "116f2c8e2911c93e0d5cacc297a3a49adcaca9f5db1e90d711bc9f960bedaa1b"}};
    for (const auto& p : past) {
        CAPTURE(p.model);
        const std::string path = scratch(std::string("past-") + p.model);
        std::filesystem::copy_file(std::string(TAPSIM_TEST_DATA "/") + p.file, path);
        RunFile f(path);
        CHECK(f.modelVersion() == p.model);
        CHECK(f.lastTap() == 4);
        CHECK(f.resultsDigest() == p.digest);
        CHECK_FALSE(f.stoppingPaths().empty());
        DiskSet disks = f.stateDisks();
        std::string message;
        try {
            runTap(disks, f.scene(), f.seed(), 5);
        } catch (const InputError& e) {
            message = e.what();
        }
        CHECK(message.find(std::string("make engine MODEL=") + p.model) != std::string::npos);
        CHECK_THROWS_AS(RunFile::create(scratch("past-new"), f.scene(), 0, f.seed()), InputError);
        CHECK(RunFile(path).resultsDigest() == p.digest);  // nothing was written
    }
}

TEST_CASE("same scene and seed give identical results; another run index gives others") {
    const std::string a = makeRun(scratch("a"), 2), b = makeRun(scratch("b"), 2);
    CHECK(a == b);
    CHECK(makeRun(scratch("c"), 2, 1) != a);
}

TEST_CASE("a run resumed from its last complete tap equals one made in one go") {
    const std::string path = scratch("resumed");
    makeRun(path, 1);
    extendRun(path, 3);
    extendRun(path, 4);
    RunFile resumed(path);
    CHECK(resumed.lastTap() == 4);
    CHECK(resumed.keptTaps() == std::vector<int>{0, 2, 4});
    CHECK(resumed.resultsDigest() == makeRun(scratch("whole"), 4));
    CHECK(resumed.snapshot(4).size() == 40);
    CHECK_THROWS_AS(resumed.snapshot(3), InputError);
}

TEST_CASE("creating over an existing run is refused; a file that is not a run is named") {
    const std::string path = scratch("exists");
    makeRun(path, 0);
    CHECK_THROWS_AS(RunFile::create(path, readScene(kGolden), 0, 1), InputError);
    const std::string garbage = scratch("garbage");
    writeFileAtomically(garbage, "this is not SQLite");
    CHECK_THROWS_AS(RunFile{garbage}, InputError);
    CHECK_THROWS_AS(RunFile{scratch("missing")}, InputError);
}

TEST_CASE("a moved run file keeps everything it read, its archive record too") {
    const std::string path = scratch("archive-entry");
    makeRun(path, 1);
    {
        Database db(path, Database::Mode::ReadWrite);
        db.exec("INSERT INTO run (key, value) VALUES ('archive', '{\"format\":\"tapsim-archive/1\"}')");
    }
    RunFile opened(path);
    REQUIRE(opened.archiveRecord() == "{\"format\":\"tapsim-archive/1\"}");
    const std::string digest = opened.resultsDigest();
    const RunFile moved(std::move(opened));
    CHECK(moved.archiveRecord() == "{\"format\":\"tapsim-archive/1\"}");
    CHECK(moved.path() == path);
    CHECK(moved.runIndex() == 0);
    CHECK(moved.lastTap() == 1);
    CHECK(moved.resultsDigest() == digest);
}

TEST_CASE("scene validation names the key, the expected range and the value") {
    const std::string good = readWholeFile(kGolden);
    CHECK(sceneError(good).empty());
    auto with = [&](const std::string& from, const std::string& to) {
        std::string s = good;
        const auto at = s.find(from);
        REQUIRE(at != std::string::npos);
        return sceneError(s.replace(at, from.size(), to));
    };
    CHECK(with("\"eps0\": 0.6", "\"eps0\": 1.5").find("grains.eps0: expected a number in [0, 1], got 1.5") !=
          std::string::npos);
    CHECK(with("\"mu\": 0.4", "\"mu\": \"high\"").find("grains.mu: expected a number") != std::string::npos);
    CHECK(with("\"taps\": 4", "\"tapz\": 4").find("taps: missing") != std::string::npos);
    CHECK(with("\"N\": 40", "\"N\": 40, \"colour\": 1").find("colour: unknown key") != std::string::npos);
    CHECK(with("\"from_tap\": 3", "\"from_tap\": 0").find("intensity[1].from_tap: expected an integer in [1,") !=
          std::string::npos);
    CHECK(with("[0, {", "[7, {").find("keep_positions[0]: expected a tap in [0, taps = 4], got 7") !=
          std::string::npos);
    CHECK(with("\"N\": 40", "\"N\": 4000").find("N: N disks of diameter d fill") != std::string::npos);
    CHECK(sceneError("{ not json").find("s.json: not valid JSON") != std::string::npos);
}

TEST_CASE("the system's keys: species, box.sides, box.floor, protocol; refused for past models, checked") {
    const std::string mixture = readWholeFile(kMixture), equal = readWholeFile(kGolden);
    CHECK(sceneError(mixture).empty());
    auto edit = [](std::string s, const std::string& from, const std::string& to) {
        const auto at = s.find(from);
        REQUIRE(at != std::string::npos);
        return sceneError(s.replace(at, from.size(), to));
    };
    auto says = [](const std::string& error, const std::string& what) {
        CAPTURE(error);
        CAPTURE(what);
        CHECK(error.find(what) != std::string::npos);
    };
    const std::string species = "[{\"d\": 0.0149, \"fraction\": 0.5}, {\"d\": 0.02086, \"fraction\": 0.5}]";
    says(edit(mixture, "\"N\": 40,", "\"N\": 40, \"model\": \"tapsim-model-3\","),
         "species: is a key of tapsim-model-4, not of tapsim-model-3");
    says(edit(equal, "\"N\": 40,", "\"N\": 40, \"model\": \"tapsim-model-2\", \"protocol\": \"dilation_kick\","),
         "protocol: is a key of tapsim-model-4, not of tapsim-model-2");
    CHECK(edit(equal, "\"N\": 40,", "\"N\": 40, \"model\": \"tapsim-model-3\",").empty());  // without them: read
    says(edit(equal, "\"width\": 0.2,", "\"width\": 0.2, \"sides\": \"periodic\", \"x\": 0,"), "box.x: unknown key");
    says(edit(equal, "\"d\": 0.01784,", "\"d\": 0.01784, \"species\": " + species + ","),
         "d: goes with equal disks; the species give the diameters");
    says(edit(mixture, "\"fraction\": 0.5}]", "\"fraction\": 0.4}]"), "species: the fractions sum to 0.9; they must sum to 1");
    says(edit(mixture, "{\"d\": 0.02086, \"fraction\": 0.5}", "{\"d\": 0.0149, \"fraction\": 0.5}"),
         "species[1]: diameter 0.0149 given twice");
    says(edit(mixture, species, "[{\"d\": 0.0149, \"fraction\": 1}]"), "species: expected two or more");
    says(edit(mixture, species, "{\"distribution\": \"lognormal\", \"d\": 0.0178, \"dispersity\": 0.05}"),
         "species.distribution: expected one of");
    says(edit(mixture, species, "{\"distribution\": \"uniform\", \"d\": 0.0178, \"dispersity\": 0.5}"),
         "species.dispersity: expected a number in [0.0001, 0.3], got 0.5");
    CHECK(edit(mixture, species, "{\"distribution\": \"gaussian\", \"d\": 0.0178, \"dispersity\": 0.05}").empty());
    says(edit(mixture, "\"sides\": \"periodic\"", "\"sides\": \"open\""), "box.sides: expected one of");
    says(edit(mixture, "\"width\": 0.2,", "\"width\": 0.06,"), "box.width: periodic sides need a width of at least 4");
    says(edit(mixture, "\"floor_spacing\": 0.0267", "\"floor_spacing\": 0.01"),
         "box.floor_spacing: expected a number in [0.0178, 0.2], got 0.01");
    says(edit(mixture, "\"floor_d\": 0.0178,\n          \"floor_spacing\": 0.0267", "\"floor_d\": 0.019, \"floor_spacing\": 0.019"),
         "box.floor_spacing: round(width / floor_spacing) = 11 disks of floor_d 0.019 do not fit the width 0.2");
    says(edit(mixture, "\"floor\": \"rough\", ", ""), "box.floor_d: applies to \"floor\": \"rough\" only");
    says(edit(mixture, ", \"floor_d\": 0.0178", ""), "box.floor_d: missing");
    says(edit(equal, "\"N\": 40,", "\"N\": 40, \"protocol\": \"shear\","), "protocol: expected one of");
}

TEST_CASE("keys written at their default name the same runs as keys left out") {
    const SceneFile bare = parseScene(readWholeFile(kGolden), "bare.json");
    std::string s = readWholeFile(kGolden);
    s.replace(s.find("\"width\": 0.2,"), 13, "\"width\": 0.2, \"sides\": \"walls\", \"floor\": \"flat\",");
    s.replace(s.find("\"N\": 40,"), 8, "\"N\": 40, \"protocol\": \"dilation_kick\",");
    const SceneFile written = parseScene(s, "written.json");
    CHECK(canonicalSimulation(written) == canonicalSimulation(bare));
    CHECK(canonicalSimulation(parseScene(readWholeFile(kMixture), "m.json")) != canonicalSimulation(bare));
}
