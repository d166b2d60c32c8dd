#include "Drift.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tapsim {

TapWindow steadyState(int taps) { return {taps * 4 / 5, taps}; }

bool Drift::significant() const { return std::abs(slope) > 2 * error; }  // false when error is NaN

namespace {
// Least-squares slope of value against tap over the samples in the window
// (centred sums: exact enough for a few thousand taps).
double slopeOf(const std::vector<Sample>& run, TapWindow w) {
    double n = 0, mt = 0, mv = 0;
    for (const auto& s : run)
        if (s.tap >= w.first && s.tap <= w.last) {
            n += 1;
            mt += s.tap;
            mv += s.value;
        }
    if (n < 3)
        throw std::invalid_argument("drift: a run has " + std::to_string(static_cast<int>(n)) + " taps in " +
                                    std::to_string(w.first) + ".." + std::to_string(w.last) + ", at least 3 needed");
    mt /= n;
    mv /= n;
    double stt = 0, stv = 0;
    for (const auto& s : run)
        if (s.tap >= w.first && s.tap <= w.last) {
            stt += (s.tap - mt) * (s.tap - mt);
            stv += (s.tap - mt) * (s.value - mv);
        }
    return stv / stt;
}
}  // namespace

Drift driftOver(const std::vector<std::vector<Sample>>& runs, TapWindow window) {
    if (runs.empty()) throw std::invalid_argument("drift: no runs");
    Drift d;
    d.runs = static_cast<int>(runs.size());
    std::vector<double> slopes;
    for (const auto& r : runs) slopes.push_back(slopeOf(r, window));
    const double n = d.runs;
    double mean = 0;
    for (double s : slopes) mean += s;
    mean /= n;
    double ss = 0;
    for (double s : slopes) ss += (s - mean) * (s - mean);
    d.slope = mean;
    d.error = d.runs > 1 ? std::sqrt(ss / (n - 1) / n) : std::nan("");
    return d;
}

}  // namespace tapsim
