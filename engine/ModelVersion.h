// The model version: names the physics and numerics that produce a run's
// results. It changes whenever any result could change (collision rule,
// stopping rules, event order, random streams, insertion, the tap cycle).
// The golden test (tests/engine/test_runfile.cpp) pins the results digest of a
// small scene under each version, so a change of results cannot pass without
// a new version here.
//
// A scene runs under the current version unless it names another with its
// key "model" (data/README.md); the engine runs these:
//   tapsim-model-2  Zeno runs ended by model 2's rule (ZenoRule::Model2);
//                   kept so that model-2 run files and the archive of them
//                   stay reproducible bit for bit.
//   tapsim-model-3  the study's detachment rule and a safety net (ZenoRule::Study).
#pragma once

namespace tapsim {

inline constexpr const char* kModelVersion = "tapsim-model-3";
inline constexpr const char* kModel2Version = "tapsim-model-2";

// The analysis version: names the definitions of the observables that
// `analyse` computes (engine/analysis). It changes whenever analysis tables
// could change for the same run and settings; the pipeline names its
// analysis stamps by it, so a change reanalyses every run (and simulates none).
inline constexpr const char* kAnalysisVersion = "tapsim-analysis-1";

}  // namespace tapsim
