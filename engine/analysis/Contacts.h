// Pairs of nearby disks and the contact statistics (paper/model.md, "Contacts").
//
// Two disks i and j are in contact when their centre distance (across the
// periodic seam by the nearest image, Geometry::separation) is below the
// cutoff d_c (r_i + r_j), d_c in [1, 1.15]: a multiple of the pair's sum of
// radii, d_c d for equal disks. For the bulk disks (centres in the bulk
// window) the coordination number N_c of a disk counts its contacting disks,
// bulk or not; the floor, a rough floor's fixed disks and the side walls are
// not disks of the pile and never count (with the default margins no bulk
// disk can touch them anyway). Disks with no contact (p = 0, rattlers) are
// included, so the fractions N_c^(p), p = 0..p_max, sum to 1 and
// sum_p p N_c^(p) = <N_c>.
//
// p_max (contactBound) is the most neighbours one disk can hold. Neighbours of
// a disk of radius R closer than d_c (R + r) that do not overlap each other
// lie side by side around it, each seen under a half-angle of at least
// asin(r / (d_c (R + r))); with the largest and smallest radii of the packing
// (the bounds of the scene's size distribution, Packing::rMin and rMax, so that
// every run of a scene has the same columns) and the largest cutoff that gives
//     p_max = floor(pi / asin(r_min / (1.15 (r_max + r_min)))),
// 6 for equal disks (seven need d_c >= 1 / (2 sin(pi/7)) = 1.152), 8 for a
// disk of diameter 1.4 d among disks of diameter d (7 at d_c = 1).
#pragma once

#include <vector>

#include "Packing.h"
#include "Vec2.h"
#include "Window.h"

namespace tapsim {

inline constexpr double kMaxContactCutoff = 1.15;  // in r_i + r_j: keeps p <= 6 for equal disks

struct NeighbourPair {
    int i = 0, j = 0;     // i < j
    double distance = 0;  // centre distance |bond|, L
    Vec2 bond;            // p_j - p_i by the nearest image, L
};

// Every pair with centre distance < reach (r_i + r_j), each once, ordered by
// (i, j). Sweep over the disks sorted by x (and across the seam for periodic
// sides): O(N k) for k disks per strip of width reach 2 r_max.
std::vector<NeighbourPair> neighbourPairs(const Packing& packing, double reach);

// The most contacts a disk of the packing can have (p_max above).
int contactBound(const Packing& packing);

struct ContactStatistics {
    double cutoff = 0;            // d_c, in r_i + r_j
    int bulkDisks = 0;            // disks with centre in the window
    double meanCoordination = 0;  // <N_c> over the bulk disks
    std::vector<double> fraction;  // N_c^(p), p = 0..contactBound(packing)
};

// `pairs` must hold every pair closer than cutoff (r_i + r_j) (neighbourPairs
// with a larger or equal reach). Throws InputError if a bulk disk has more
// than contactBound(packing) contacts (only overlapping disks can) or the
// window holds no disk.
ContactStatistics contactStatistics(const Packing& packing, const Rect& window,
                                    const std::vector<NeighbourPair>& pairs, double cutoff);

}  // namespace tapsim
