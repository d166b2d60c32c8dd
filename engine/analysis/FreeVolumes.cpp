#include "FreeVolumes.h"

#include <cmath>
#include <numbers>

#include "Delaunay.h"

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

BulkFreeVolumes bulkFreeVolumes(const Packing& packing, const Rect& window,
                                const std::vector<std::array<int, 3>>& triangles) {
    const auto& x = packing.position;
    const Geometry& g = packing.geometry;
    const double diskArea = std::numbers::pi * packing.d * packing.d / 4;
    const bool equal = allOfNominalDiameter(packing);
    BulkFreeVolumes out;
    for (const auto& [a, b, c] : triangles) {
        if (!window.contains(x[a]) || !window.contains(x[b]) || !window.contains(x[c])) continue;
        const Vec2 ab = g.separation(x[b], x[a]), ac = g.separation(x[c], x[a]);
        const double area = 0.5 * cross(ab, ac);
        double covered = 0.5;  // the sectors, in v_d: their angles sum to pi
        if (!equal) {
            // theta at each corner as atan2(|cross|, dot) of its two edges: accurate at every angle
            const auto angle = [](Vec2 u, Vec2 w) { return std::atan2(std::abs(cross(u, w)), dot(u, w)); };
            const Vec2 bc = ac - ab;
            const double ra = packing.radius(a), rb = packing.radius(b), rc = packing.radius(c);
            covered = 0.5 * (angle(ab, ac) * ra * ra + angle(-ab, bc) * rb * rb + angle(-ac, -bc) * rc * rc) / diskArea;
        }
        const double v = area / diskArea - covered;
        out.v.push_back(v);
        out.area += (v + covered) * diskArea;
    }
    return out;
}

}  // namespace tapsim
