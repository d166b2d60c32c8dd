#include "FreeVolumes.h"

#include <cmath>
#include <numbers>

namespace tapsim {

void FreeVolumeHistogram::add(double v) {
    if (v < 0) {
        ++below;
        return;
    }
    const double k = std::floor(v / kFreeVolumeBinWidth);
    if (k >= kFreeVolumeBins)
        ++above;
    else
        ++count[static_cast<int>(k)];
}

namespace {
// v0 = (sum of the excesses) / n, error v0 / sqrt(n); none below minCount.
ExponentialTail tailOf(long long count, double excess, int minCount) {
    ExponentialTail t;
    t.count = static_cast<int>(count);
    if (count < minCount || count == 0) return t;
    t.v0 = excess / static_cast<double>(count);
    t.error = *t.v0 / std::sqrt(static_cast<double>(count));
    return t;
}
}  // namespace

ExponentialTail exponentialTail(const std::vector<double>& values, double from, int minCount) {
    long long count = 0;
    double excess = 0;
    for (double v : values) {
        if (v < from) continue;
        ++count;
        excess += v - from;
    }
    return tailOf(count, excess, minCount);
}

ExponentialTail exponentialTailOfBins(const std::vector<long long>& count, double from, int minCount) {
    long long n = 0;
    double excess = 0;
    for (std::size_t k = 0; k < count.size(); ++k) {
        const double lo = static_cast<double>(k) * kFreeVolumeBinWidth;
        if (lo < from - 1e-9 || count[k] == 0) continue;  // 1e-9: a bin edge at `from` read back from text
        n += count[k];
        excess += static_cast<double>(count[k]) * (lo + kFreeVolumeBinWidth / 2 - from);
    }
    return tailOf(n, excess, minCount);
}

std::vector<double> bulkFreeVolumes(const std::vector<Vec2>& positions, double d, const Rect& window,
                                    const std::vector<std::array<int, 3>>& triangles) {
    const double diskArea = std::numbers::pi * d * d / 4;
    std::vector<double> v;
    for (const auto& [a, b, c] : triangles) {
        if (!window.contains(positions[a]) || !window.contains(positions[b]) || !window.contains(positions[c]))
            continue;
        v.push_back(triangleArea(positions[a], positions[b], positions[c]) / diskArea - 0.5);
    }
    return v;
}

}  // namespace tapsim
