// A scene as read from its JSON file (keys and units: data/README.md): the
// physics' Scene (engine/Scene.h) and the JSON it was read from.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ModelVersion.h"
#include "Scene.h"

namespace tapsim {

struct SceneFile : Scene {
    // The optional "analysis" object: settings of the `analyse` stage, read
    // and validated there. It does not change a run, so it is not stored in
    // the run file and not part of `simulation`.
    nlohmann::json analysis = nlohmann::json::object();
    // Everything of the scene but "analysis", "runs" and "description": what
    // determines the results of each of its runs (stored in the run file in
    // canonical form, canonicalJson; the pipeline names run files by its hash).
    nlohmann::json simulation;
    // The keys of `simulation` written at their default value (JSON
    // pointers, "/kick", "/stopping/tau_tr_reading"; children before their
    // parent): they change no run, so canonicalSimulation leaves them out.
    std::vector<std::string> defaulted;
};

// What determines the results of a scene's runs, as canonical JSON text:
// `simulation` without the keys written at their default value, so that a
// key written at its default and the key left out give one text (and one
// run name, stages/common/RunName.h).
std::string canonicalSimulation(const SceneFile& scene);

// Parses and validates a scene; `where` names its file in messages. A scene
// without the key "model" runs under `model`. Throws InputError naming the
// key, the allowed range and the value found.
SceneFile parseScene(const std::string& text, const std::string& where, const std::string& model = kModelVersion);
SceneFile readScene(const std::string& path, const std::string& model = kModelVersion);

}  // namespace tapsim
