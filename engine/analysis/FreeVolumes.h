// Delaunay free volumes (paper/model.md, "Delaunay free volume").
//
// The pore of a triangle of the packing's triangulation (Delaunay.h) is the
// part of it that its three disks do not cover: the triangle less the three
// sectors of the disks at its corners, of angles theta_k and areas
// theta_k r_k^2 / 2. In units of the nominal disk area v_d = pi d^2 / 4 the
// free volume is
//     v = (A_triangle - sum_k theta_k r_k^2 / 2) / v_d.
// For disks all of diameter d the angles sum to pi, the sectors cover v_d / 2
// and v = A_triangle / v_d - 1/2, computed so (the study's definition, to the
// bit): hexagonal cells give sqrt(3)/pi - 1/2 = 0.0513, square cells (split
// into two triangles) 2/pi - 1/2 = 0.1366. Bulk triangles have all three
// corners in the bulk window, so none touches a wall, the floor or the free
// surface; with periodic sides the corners are placed by the nearest image
// from the first, so a triangle across the seam is whole.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "Packing.h"
#include "Vec2.h"
#include "Window.h"

namespace tapsim {

// Fixed bins, the same for every tap, run and scene so that histograms add:
// bin k holds k w <= v < (k + 1) w, w = 0.005, k = 0 .. 399 (v up to 2).
// Both peaks fall well inside a bin ([0.050, 0.055) and [0.135, 0.140)).
inline constexpr double kFreeVolumeBinWidth = 0.005;
inline constexpr int kFreeVolumeBins = 400;

struct FreeVolumeHistogram {
    std::array<int, kFreeVolumeBins> count{};
    int below = 0;  // v < 0 (flat triangles)
    int above = 0;  // v >= kFreeVolumeBins * kFreeVolumeBinWidth
    void add(double v);
};

// Maximum-likelihood exponential tail: for the n values v_k >= from, the
// excesses v_k - from of P(v) ~ exp(-v / v0) are exponential with mean v0, so
//     v0 = (1/n) sum_k (v_k - from),   standard error v0 / sqrt(n).
// No estimate (nullopt) when n < minCount.
struct ExponentialTail {
    int count = 0;  // values in the tail
    std::optional<double> v0, error;
};
ExponentialTail exponentialTail(const std::vector<double>& values, double from, int minCount);

// The same estimator over histograms pooled from many packings (runs x taps,
// the figures' v0_pore): bin k holds count[k] values in [k w, (k + 1) w)
// (w = kFreeVolumeBinWidth), each bin wholly at or above `from` counts its
// values at its centre, the bins below `from` are left out.
ExponentialTail exponentialTailOfBins(const std::vector<long long>& count, double from, int minCount);

// The bulk triangles' free volumes v, in the order of `triangles`, and their
// total area sum_k (v_k + c_k) v_d (L^2), c_k the sectors' share of v_d (1/2
// for equal disks), added in the same order.
struct BulkFreeVolumes {
    std::vector<double> v;
    double area = 0;
};
BulkFreeVolumes bulkFreeVolumes(const Packing& packing, const Rect& window,
                                const std::vector<std::array<int, 3>>& triangles);

// Area of a triangle, positive when counter-clockwise (L^2).
inline double triangleArea(Vec2 a, Vec2 b, Vec2 c) { return 0.5 * cross(b - a, c - a); }

}  // namespace tapsim
