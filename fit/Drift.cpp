#include "Drift.h"

#include "Statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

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
    const Estimate e = meanWithError(slopes);
    d.slope = e.value;
    d.error = e.error;
    return d;
}

namespace {
// The least-squares line through (t, v) for t in the window: intercept at t = 0, slope.
std::pair<double, double> lineOf(const std::vector<double>& v, TapWindow w) {
    double n = 0, mt = 0, mv = 0;
    for (int t = w.first; t <= w.last; ++t) {
        n += 1;
        mt += t;
        mv += v[static_cast<std::size_t>(t)];
    }
    mt /= n;
    mv /= n;
    double stt = 0, stv = 0;
    for (int t = w.first; t <= w.last; ++t) {
        stt += (t - mt) * (t - mt);
        stv += (t - mt) * (v[static_cast<std::size_t>(t)] - mv);
    }
    const double b = stv / stt;
    return {mv - b * mt, b};
}
}  // namespace

Plateau plateauOf(const std::vector<std::vector<Sample>>& runs, int taps) {
    if (runs.empty()) throw std::invalid_argument("plateau: no runs");
    if (taps < 10) throw std::invalid_argument("plateau: " + std::to_string(taps) + " taps, at least 10 needed");
    const auto size = static_cast<std::size_t>(taps) + 1;
    // each run's series by tap, and the mean curve
    std::vector<std::vector<double>> series;
    std::vector<double> mean(size, 0.0);
    for (const auto& run : runs) {
        std::vector<double> v(size, std::nan(""));
        for (const auto& s : run)
            if (s.tap >= 0 && s.tap <= taps) v[static_cast<std::size_t>(s.tap)] = s.value;
        for (std::size_t t = 0; t < size; ++t) {
            if (std::isnan(v[t])) throw std::invalid_argument("plateau: a run has no value at tap " + std::to_string(t));
            mean[t] += v[t] / static_cast<double>(runs.size());
        }
        series.push_back(std::move(v));
    }
    Plateau p;
    p.creep = {taps / 2, taps};
    const auto [a, b] = lineOf(mean, p.creep);
    std::vector<double> deficit(size);
    for (std::size_t t = 0; t < size; ++t) deficit[t] = a + b * static_cast<double>(t) - mean[t];
    const auto smoothed = [&](int t) {
        double sum = 0;
        int n = 0;
        for (int k = std::max(0, t - 2); k <= std::min(taps, t + 2); ++k, ++n) sum += deficit[static_cast<std::size_t>(k)];
        return sum / n;
    };
    const double start = smoothed(0);
    if (!(start > 0)) throw std::invalid_argument("plateau: the mean rho(t) does not rise above its creep line's start");
    p.tap = taps;
    for (int t = 0; t <= taps; ++t)
        if (smoothed(t) <= kPlateauFraction * start) {
            p.tap = t;
            break;
        }
    std::vector<double> levels, slopes;
    for (const auto& v : series) {
        const auto [ra, rb] = lineOf(v, p.creep);
        levels.push_back(ra + rb * p.tap);
        slopes.push_back(rb);
    }
    p.level = a + b * p.tap;
    p.levelError = meanWithError(levels).error;
    const Estimate slope = meanWithError(slopes);
    p.slope = b;
    p.slopeError = slope.error;
    return p;
}

}  // namespace tapsim
