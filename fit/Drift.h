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

// The end of the fast rise, and the creep after it. Our packings rise fast
// and then creep; the plateau is the level the fast rise ends at, beside the
// mean over the last fifth (which the creep lifts) and the fitted rho_inf.
//
// The creep is the least-squares line L(t) = a + b t through the mean over
// runs of rho(t) over the second half of the taps (the window of `creep`).
// The deficit D(t) = L(t) - rho(t) of the mean curve, averaged over the five
// taps t-2..t+2 (fewer at the ends), falls from D(0) as the fast rise ends:
// the plateau's tap is the first at which it is at most kPlateauFraction of
// D(0), its level L at that tap. The level's error is the standard error over
// runs of each run's own line at that tap, the slope's that of the runs'
// slopes (fit/Statistics.h: NaN for one run). The level moves with the
// fraction only by the creep over the taps it moves the tap by (b dt).
inline constexpr double kPlateauFraction = 0.05;

struct Plateau {
    int tap = 0;
    double level = 0, levelError = 0;  // L(tap)
    double slope = 0, slopeError = 0;  // b, per tap
    TapWindow creep{0, 0};
};

// The plateau of runs of `taps` taps, each with every tap 0..taps. Throws
// std::invalid_argument for no runs, fewer than 10 taps, a missing tap, or a
// curve that does not rise (D(0) <= 0).
Plateau plateauOf(const std::vector<std::vector<Sample>>& runs, int taps);

}  // namespace tapsim
