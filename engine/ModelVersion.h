// The model version: names the physics and numerics that produce a run's
// results. It changes whenever any result could change (collision rule,
// stopping rules, event order, random streams, insertion, the tap cycle).
// The golden test (tests/engine/test_golden.cpp) pins the results digest of a
// small scene, so a change of results cannot pass without a new version here.
#pragma once

namespace tapsim {

inline constexpr const char* kModelVersion = "tapsim-model-2";

// The analysis version: names the definitions of the observables that
// `analyse` computes (engine/analysis). It changes whenever analysis tables
// could change for the same run and settings; the pipeline names its
// analysis stamps by it, so a change reanalyses every run (and simulates none).
inline constexpr const char* kAnalysisVersion = "tapsim-analysis-1";

}  // namespace tapsim
