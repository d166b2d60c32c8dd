// The model version: names the physics and numerics that produce a run's
// results. It changes whenever any result could change (collision rule,
// stopping rules, event order, random streams, insertion, the tap cycle, the
// engine's numerics). The golden test (tests/engine/test_runfile.cpp, "golden
// digest") pins the results digest of a small scene under it, so a change of
// results cannot pass without a new version here.
//
// This engine simulates the current version only. The runs of earlier
// versions (the archive holds model 2's) are read by every stage but
// simulated by the engine of the commit named below: `make engine
// MODEL=<version>` builds it into build/engines/<commit>, and the Makefile
// uses it for the scenes of that version (paper/model.md, "Model versions").
#pragma once

#include <string>

namespace tapsim {

// tapsim-model-4: the study's detachment rule and a safety net, on the
// neighbour-list core (square neighbourhoods, per-disk bodies).
inline constexpr const char* kModelVersion = "tapsim-model-4";

struct PastModel {
    const char* version;
    const char* commit;  // the last commit whose engine simulates it bit for bit
    const char* what;
};
// The Makefile reads the lines of this table (one entry a line).
inline constexpr PastModel kPastModels[] = {
    {"tapsim-model-2", "1d81d26baeaa784a57906d38d0e70ca7d8bc7796", "model 2's Zeno rule, on the cell-list core"},
    {"tapsim-model-3", "1d81d26baeaa784a57906d38d0e70ca7d8bc7796", "the study's detachment rule, on the cell-list core"},
};

// The one past version with stopping keys and a taps schema of its own
// (engine/store/SceneFile.cpp and RunFile.cpp read them).
inline constexpr const char* kModel2Version = "tapsim-model-2";

// The past model of that name, or nullptr.
inline const PastModel* pastModel(const std::string& version) {
    for (const PastModel& m : kPastModels)
        if (version == m.version) return &m;
    return nullptr;
}

// Does `version` name a model whose runs this program reads (the current one or a past one)?
inline bool knownModel(const std::string& version) { return version == kModelVersion || pastModel(version); }

// Why this engine does not simulate `version` (empty if it does): the
// message for a scene or run of a past model version.
inline std::string notSimulated(const std::string& version) {
    if (version == kModelVersion) return {};
    const PastModel* m = pastModel(version);
    if (!m) return "model version \"" + version + "\" is unknown (engine/ModelVersion.h)";
    return std::string("its model version ") + version + " (" + m->what + ") is simulated by the engine of commit " +
           std::string(m->commit).substr(0, 12) + ", not by this one (" + kModelVersion + "): `make engine MODEL=" +
           version + "` builds it, and make uses it for such scenes";
}

// The analysis version: names the definitions of the observables that
// `analyse` computes (engine/analysis). It changes whenever analysis tables
// could change for the same run and settings; the pipeline names its
// analysis stamps by it, so a change reanalyses every run (and simulates none).
inline constexpr const char* kAnalysisVersion = "tapsim-analysis-1";

}  // namespace tapsim
