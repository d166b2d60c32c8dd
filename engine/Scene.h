// A scene: one simulation set (paper/model.md), read from a JSON file whose keys
// and units are documented in data/README.md. Everything that determines the
// results of a run is here; a run adds only its index.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "Grains.h"
#include "ModelVersion.h"
#include "Settler.h"

namespace tapsim {

// From tap `fromTap` on (until the next step), the intensity is xi.
struct IntensityStep {
    int fromTap = 0;
    double xi = 0;  // dimensionless; 0.03 is "3 %"
};

// The most runs a scene may have ("runs" is in [1, kMaxRuns]).
inline constexpr int kMaxRuns = 100'000;

struct Scene {
    std::string description;
    // The model version it runs under (engine/ModelVersion.h): the key
    // "model", else the version the scene is read for. It is stored and
    // hashed beside `simulation`, not in it, so a scene that names the
    // version it is read for has the same runs as one that does not.
    std::string model;
    Grains grains;
    int N = 1000;
    double d = 0.01784;       // diameter, L
    Container box;            // width, L
    double fillHeight = 0.5;  // random insertion into [0, width] x [0, fillHeight], L
    std::vector<IntensityStep> intensity;
    int taps = 0;  // taps after the zero tap: t = 1 .. taps
    std::uint64_t seed = 0;
    int runs = 1;
    std::vector<int> keepPositions;  // sorted, unique taps whose positions are kept
    StoppingRules stopping;
    // The optional "analysis" object: settings of the `analyse` stage, read
    // and validated there. It does not change a run, so it is not stored in
    // the run file and not part of `simulation`.
    nlohmann::json analysis = nlohmann::json::object();
    // Everything of the scene but "analysis", "runs" and "description": what
    // determines the results of each of its runs (stored in the run file in
    // canonical form; the pipeline names run files by its hash).
    nlohmann::json simulation;

    double xiAt(int tap) const;
    bool keepsPositionsAt(int tap) const;
};

// Parses and validates a scene; `where` names its file in messages. A scene
// without the key "model" runs under `model`. Throws InputError naming the
// key, the allowed range and the value found.
Scene parseScene(const std::string& text, const std::string& where, const std::string& model = kModelVersion);
Scene readScene(const std::string& path, const std::string& model = kModelVersion);

// The scene as canonical JSON text: keys sorted, no spaces, numbers in
// shortest round-trip form. Equal scenes give equal bytes.
std::string canonicalJson(const nlohmann::json& j);

}  // namespace tapsim
