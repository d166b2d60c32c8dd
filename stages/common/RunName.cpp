#include "RunName.h"

#include "Errors.h"
#include "JsonReader.h"
#include "ModelVersion.h"
#include "Sha256.h"

namespace tapsim {

void checkModelOption(const std::string& model) {
    if (knownModel(model)) return;
    std::string known = kModelVersion;
    for (const PastModel& m : kPastModels) known += std::string(", ") + m.version;
    throw InputError("option --model: expected one of " + known + " (engine/ModelVersion.h), got \"" + model + "\"");
}

std::string simulationKey(const SceneFile& scene) { return scene.model + '\n' + canonicalSimulation(scene); }

std::string runName(const SceneFile& scene, int index) {
    Sha256 h;
    h.update(simulationKey(scene) + '\n' + std::to_string(index));
    return h.hexDigest().substr(0, 20);
}

std::string analysisName(const std::string& run, const nlohmann::json& analysis) {
    Sha256 h;
    h.update(std::string(kAnalysisVersion) + '\n' + canonicalJson(analysis) + '\n' + run);
    return h.hexDigest().substr(0, 12);
}

}  // namespace tapsim
