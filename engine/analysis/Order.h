// Bond-orientational order of a packing, and where in the box it sits
// (paper/model.md, "Order": not a quantity of the study, ours for the slow creep).
//
// The neighbours of a disk i are the disks j whose centres lie closer than a
// cutoff d_o (r_i + r_j) (across the periodic seam by the nearest image; d_o
// 1.2 by default: for equal disks the first shell of the hexagonal packing is
// at d, its second at sqrt(3) d, the square packing's diagonal at sqrt(2) d,
// so 1.2 d holds exactly the contacts of both). Its six-fold order is
//     psi6_j = (1 / n_j) sum_k exp(6 i theta_jk),
// theta_jk the angle of the bond j -> k: |psi6_j| = 1 wherever the neighbours
// sit at multiples of 60 degrees (hexagonal packing, also a disk of its
// bottom row, whose neighbours are at 0, 60, 120 and 180 degrees), 0 in the
// square packing (its four bonds cancel), about 0.3-0.5 in a random dense
// packing; a disk with no neighbour has psi6 = 0. A disk is ordered when
// |psi6_j| >= a threshold (0.7 by default, a usual reading of "locally
// hexagonal"). The floor, a rough floor's disks and the walls are not
// neighbours.
//
// Regions (the bulk window of Window.h sets them): "floor", the centres below
// the window; "walls", those beside it, between its bottom and top (none with
// periodic sides: the window spans the period); "bulk", those inside it. Disks
// above the window (the surface layer) count in none.
#pragma once

#include <array>
#include <complex>
#include <vector>

#include "Contacts.h"
#include "Packing.h"
#include "Window.h"

namespace tapsim {

struct OrderRule {
    double cutoff = 1.2;       // d_o, in r_i + r_j
    double orderedFrom = 0.7;  // |psi6_j| of an ordered disk
};

struct RegionOrder {
    int disks = 0;
    double meanPsi6 = 0;         // mean |psi6_j| (NaN without disks)
    double orderedFraction = 0;  // share with |psi6_j| >= orderedFrom (NaN without disks)
    double globalPsi6 = 0;       // |mean psi6_j|: one orientation across the region (NaN without disks)
};

inline constexpr std::array<const char*, 3> kOrderRegions = {"floor", "walls", "bulk"};

struct OrderStatistics {
    std::array<RegionOrder, 3> regions;  // in the order of kOrderRegions
};

// psi6_j of every disk; `pairs` must hold every pair closer than cutoff (r_i + r_j).
std::vector<std::complex<double>> sixfoldOrder(const Packing& packing, const std::vector<NeighbourPair>& pairs,
                                               double cutoff);

OrderStatistics orderStatistics(const Packing& packing, const Rect& window, const std::vector<NeighbourPair>& pairs,
                                const OrderRule& rule);

}  // namespace tapsim
