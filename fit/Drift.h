// Whether a scene has settled: the drift of rho over its steady state.
//
// The steady state of a run of T taps is its last fifth, taps floor(4T/5) to
// T (the taps the figures pool as such). Its drift is the slope of rho(t)
// over those taps, fitted by least squares to each run on its own; the
// scene's drift is the mean of the runs' slopes, its error their standard
// error. The runs are independent, the taps of one run are not (successive
// packings share most of their disks' places), so the scatter about one
// run's line would understate the error; one run alone has no error (NaN).
#pragma once

#include <vector>

namespace tapsim {

struct TapWindow {
    int first, last;  // taps first..last, both included
};

// The steady state of a run of `taps` taps: its last fifth.
TapWindow steadyState(int taps);

struct Sample {
    int tap;
    double value;
};

struct Drift {
    double slope = 0;  // per tap: the mean over runs of d rho / d t
    double error = 0;  // standard error of that mean; NaN for one run
    int runs = 0;
    // The slope differs from zero by more than twice its error.
    bool significant() const;
};

// The drift over `window` of each run's series (in any order; taps outside
// the window are ignored). Throws std::invalid_argument for no runs or a run
// with fewer than 3 taps in the window.
Drift driftOver(const std::vector<std::vector<Sample>>& runs, TapWindow window);

}  // namespace tapsim
