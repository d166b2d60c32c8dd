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

ExponentialTail exponentialTail(const std::vector<double>& values, double from, int minCount) {
    ExponentialTail t;
    double excess = 0;
    for (double v : values) {
        if (v < from) continue;
        ++t.count;
        excess += v - from;
    }
    if (t.count < minCount || t.count == 0) return t;
    t.v0 = excess / t.count;
    t.error = *t.v0 / std::sqrt(static_cast<double>(t.count));
    return t;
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
