// The names the pipeline gives run files and their analyses (stages/plan;
// data/archive/README.md): content, not position, decides them.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "SceneFile.h"

namespace tapsim {

// InputError unless `model` (option --model) names a model version whose
// runs this program reads (engine/ModelVersion.h), the first part of a run's name.
void checkModelOption(const std::string& model);

// What determines the runs of a scene: its model version and its
// simulation part without the keys written at their default value
// (canonicalSimulation). Two scenes with the same key have the same runs.
std::string simulationKey(const SceneFile& scene);

// Run `index` of a scene: the first 20 hex digits of the SHA-256 of its
// simulationKey and the index.
std::string runName(const SceneFile& scene, int index);

// The analysis of a run: the first 12 hex digits of the SHA-256 of the
// analysis version, the scene's analysis settings and the run's name.
std::string analysisName(const std::string& run, const nlohmann::json& analysis);

}  // namespace tapsim
