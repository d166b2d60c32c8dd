// Issue 33, N4: a run's name comes from its effective parameters. A scene key
// written at its default value names the same run as the key left out (else
// the archived run is simulated again), a key at another value names another
// run, and the names of the archived runs are those of today.
#include <doctest/doctest.h>

#include <filesystem>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "ModelVersion.h"
#include "RunName.h"
#include "SceneFile.h"
#include "StoppingRules.h"

namespace {

using nlohmann::json;

json baseScene() {
    return json::parse(R"({
      "grains": {"eps0": 0.6, "mu": 0.4, "beta0": 0.5, "v0": 0.02},
      "N": 150, "d": 0.01784, "box": {"width": 0.25, "fill_height": 0.3},
      "taps": 3, "intensity": [{"from_tap": 0, "xi": 0.03}], "seed": 1})");
}

std::string nameOf(const json& scene) { return tapsim::runName(tapsim::parseScene(scene.dump(), "scene"), 0); }

// `scene` with `stopping` as its stopping object.
json withStopping(json scene, const json& stopping) {
    scene["stopping"] = stopping;
    return scene;
}

}  // namespace

TEST_CASE("every defaulted scene key written at its default names the run of the key left out") {
    const tapsim::StoppingRules d;  // the engine's defaults (data/README.md lists them)
    const json base = baseScene();
    const std::string name = nameOf(base);

    // Top-level keys with a default.
    for (const auto& [key, value] : {std::pair<const char*, json>{"kick", "uniform"},
                                     {"keep_positions", json::array()},
                                     {"stopping", json::object()},
                                     {"runs", 1},
                                     {"description", ""},
                                     {"model", tapsim::kModelVersion}}) {
        CAPTURE(key);
        json s = base;
        s[key] = value;
        CHECK(nameOf(s) == name);
    }
    // Every stopping key of the current model at its default.
    const json stoppingDefaults = {{"energy_translational", d.energyTranslational},
                                   {"energy_rotational", d.energyRotational},
                                   {"quiet_collisions", d.quietCollisions},
                                   {"tau_tr_reading", "running_mean"},
                                   {"tau_tr_factor", d.tauTrFactor},
                                   {"detach_collisions", d.detachCollisions},
                                   {"net_span", d.netSpan},
                                   {"net_collisions", d.netCollisions},
                                   {"detach_move", d.detachMove},
                                   {"max_slowdowns", d.maxSlowdowns},
                                   {"event_budget", d.eventBudget}};
    for (const auto& [key, value] : stoppingDefaults.items()) {
        CAPTURE(key);
        CHECK(nameOf(withStopping(base, {{key, value}})) == name);
    }
    CHECK(nameOf(withStopping(base, stoppingDefaults)) == name);
    // tau_tr applies to the fixed reading: written at its default beside it.
    const std::string fixed = nameOf(withStopping(base, {{"tau_tr_reading", "fixed"}}));
    CHECK(fixed != name);
    CHECK(nameOf(withStopping(base, {{"tau_tr_reading", "fixed"}, {"tau_tr", d.tauTr}})) == fixed);
    // keep_positions: a range's "to" at its default, the last tap.
    json range = base, rangeTo = base;
    range["keep_positions"] = json::array({{{"from", 0}, {"step", 1}}});
    rangeTo["keep_positions"] = json::array({{{"from", 0}, {"to", 3}, {"step", 1}}});
    CHECK(nameOf(rangeTo) == nameOf(range));
    CHECK(nameOf(range) != name);
    // Model 2's keys of its own rule.
    json m2 = base;
    m2["model"] = tapsim::kModel2Version;
    const std::string model2 = nameOf(m2);
    CHECK(model2 != name);
    const json model2Defaults = {{"zeno_span", 1e-3}, {"zeno_collisions", 10}};
    for (const auto& [key, value] : model2Defaults.items()) {
        CAPTURE(key);
        CHECK(nameOf(withStopping(m2, {{key, value}})) == model2);
    }
}

TEST_CASE("a key at any other value names another run") {
    const json base = baseScene();
    const std::string name = nameOf(base);
    json gaussian = base;
    gaussian["kick"] = "gaussian";
    CHECK(nameOf(gaussian) != name);
    std::set<std::string> names{name, nameOf(gaussian)};
    const json others = {{"energy_translational", 5e-6}, {"quiet_collisions", 11}, {"tau_tr_factor", 0.2},
                         {"net_span", 1e-7}, {"max_slowdowns", 300}, {"event_budget", 50'000'001},
                         {"detach_move", 0.1}};
    for (const auto& [key, value] : others.items()) {
        CAPTURE(key);
        CHECK(names.insert(nameOf(withStopping(base, {{key, value}}))).second);
        // with a default beside it: still its own name, that of the key alone
        CHECK(nameOf(withStopping(base, {{key, value}, {"net_collisions", 10}})) ==
              nameOf(withStopping(base, {{key, value}})));
    }
    json kept = base;
    kept["keep_positions"] = json::array({{{"from", 0}, {"to", 2}, {"step", 1}}});
    CHECK(names.insert(nameOf(kept)).second);
}

TEST_CASE("the archived runs keep their names: every run of every archived scene names an entry") {
    namespace fs = std::filesystem;
    // (the scenes of data/archive-model-2 are read under their model, as make verify MODEL=... reads them)
    for (const auto& [archive, model] : {std::pair{"data/archive", tapsim::kModelVersion},
                                         std::pair{"data/archive-model-2", tapsim::kModel2Version}}) {
        const fs::path dir = fs::path(TAPSIM_REPO) / archive;
        REQUIRE(fs::is_directory(dir / "scenes"));
        std::set<std::string> entries;  // the run part of each entry's name
        for (const auto& e : fs::directory_iterator(dir / "runs"))
            entries.insert(e.path().filename().string().substr(0, 20));
        std::size_t runs = 0;
        for (const auto& f : fs::directory_iterator(dir / "scenes")) {
            const tapsim::SceneFile scene = tapsim::readScene(f.path().string(), model);
            for (int r = 0; r < scene.runs; ++r, ++runs) {
                CAPTURE(f.path().string());
                CAPTURE(r);
                CHECK(entries.count(tapsim::runName(scene, r)) == 1);
            }
        }
        CAPTURE(archive);
        CHECK(runs == entries.size());
        CHECK(runs > 0);
    }
}
