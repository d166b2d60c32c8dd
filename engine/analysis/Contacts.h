// Pairs of nearby disks and the contact statistics (paper/model.md, "Contacts").
//
// Two disks are in contact when their centre distance is below the cutoff
// d_c (a multiple of d, in [1, 1.15]). For the bulk disks (centres in the
// bulk window) the coordination number N_c of a disk counts its contacting
// disks, bulk or not; the floor and the side walls are not disks and never
// count (with the default margins no bulk disk can touch them anyway). Disks
// with no contact (p = 0, rattlers) are included, so the fractions
// N_c^(p), p = 0..6, sum to 1 and sum_p p N_c^(p) = <N_c>. Seven disks around
// one need a centre distance of d / (2 sin(pi/7)) = 1.152 d, hence p <= 6.
#pragma once

#include <array>
#include <vector>

#include "Vec2.h"
#include "Window.h"

namespace tapsim {

inline constexpr double kMaxContactCutoff = 1.15;  // in d: keeps p <= 6

struct NeighbourPair {
    int i = 0, j = 0;     // i < j
    double distance = 0;  // centre distance, L
};

// Every pair with centre distance < maxDistance (L), ordered by (i, j).
// Sweep over the disks sorted by x: O(N k) for k disks per maxDistance strip.
std::vector<NeighbourPair> neighbourPairs(const std::vector<Vec2>& positions, double maxDistance);

struct ContactStatistics {
    double cutoff = 0;       // d_c / d
    int bulkDisks = 0;       // disks with centre in the window
    double meanCoordination = 0;  // <N_c> over the bulk disks
    std::array<double, 7> fraction{};  // N_c^(p), p = 0..6
};

// `pairs` must hold every pair closer than cutoff * d (neighbourPairs with a
// larger or equal distance). Throws InputError if a bulk disk has more than
// six contacts (only overlapping disks can) or the window holds no disk.
ContactStatistics contactStatistics(const std::vector<Vec2>& positions, double d, const Rect& window,
                                    const std::vector<NeighbourPair>& pairs, double cutoff);

}  // namespace tapsim
