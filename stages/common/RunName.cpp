#include "RunName.h"

#include "JsonReader.h"
#include "ModelVersion.h"
#include "Sha256.h"

namespace tapsim {

std::string runName(const SceneFile& scene, int index) {
    Sha256 h;
    h.update(scene.model + '\n' + canonicalJson(scene.simulation) + '\n' + std::to_string(index));
    return h.hexDigest().substr(0, 20);
}

std::string analysisName(const std::string& run, const nlohmann::json& analysis) {
    Sha256 h;
    h.update(std::string(kAnalysisVersion) + '\n' + canonicalJson(analysis) + '\n' + run);
    return h.hexDigest().substr(0, 12);
}

}  // namespace tapsim
