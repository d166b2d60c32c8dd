// Arches (bridges) in a static packing of disks under gravity (paper/model.md,
// "Arches"; after Pugnaloni & Barker, Physica A 337, 428 (2004)).
//
// Support rule (ours; the study leaves it open). A contact of disk i is a
// disk j with |p_j - p_i| < cutoff (r_i + r_j) (across the periodic seam by
// the nearest image), the floor if y_i - r_i < (cutoff - 1) 2 r_i (the gap a
// pair of disks like i is allowed), a side wall within the same gap (no side
// wall between periodic sides), or a fixed disk f of a rough floor with
// |p_f - p_i| < cutoff (r_i + r_f); such a disk is part of the floor and is
// coded as the floor. For equal disks the cut-off is cutoff d and the gap
// (cutoff - 1) d. Let n be the unit vector from i's centre to the contact
// point (towards j's centre). A contact can carry part of i's weight only if
// its elevation above the horizontal through i's centre is at most the
// friction angle, n_y <= sin(atan mu): a contact above the equator pushes i
// down and only friction (force within atan mu of the normal) can hold it up.
// These candidates lie left (n_x < 0) or right (n_x > 0) of the vertical
// through i's centre; one exactly on it (n_x = 0: the floor, a disk exactly
// beneath) counts on both sides. On each side the support is the candidate
// most nearly beneath the centre (smallest n_y; ties to the floor, then the
// walls, then the lower disk index): the one that carries the load most
// directly, so a disk leans on a neighbour only if nothing lower holds it.
// A disk is supported when it has a support on both sides; a disk on the
// floor is supported by the floor alone (left = right = floor), and so is a
// disk in the hollow between two disks of a rough floor.
//
// Two supported disks are mutually stable when each is a support of the
// other; arches are the connected groups of mutually stable disks, size >= 2.
#pragma once

#include <vector>

#include "Contacts.h"
#include "Packing.h"

namespace tapsim {

// Support codes besides disk indices.
inline constexpr int kNoSupport = -1;
inline constexpr int kFloor = -2;  // the plane floor, or a disk of a rough floor
inline constexpr int kLeftWall = -3;
inline constexpr int kRightWall = -4;

struct Supports {
    int left = kNoSupport, right = kNoSupport;  // a disk index or one of the codes above
    bool supported() const { return left != kNoSupport && right != kNoSupport; }
    bool has(int j) const { return left == j || right == j; }
};

struct ArchRule {
    double contactCutoff = 1.02;  // centre distance below which disks touch, in r_i + r_j
    double friction = 0.4;        // Coulomb mu: largest support elevation atan(mu)
};

struct ArchAnalysis {
    std::vector<Supports> supports;          // one per disk
    std::vector<std::vector<int>> arches;    // each sorted; arches ordered by their first disk
    std::vector<int> archOf;                 // arch index of each disk, -1 if in none
    int unsupported = 0;                     // disks without a support on both sides
};

// `pairs` must hold every pair closer than contactCutoff (r_i + r_j).
ArchAnalysis findArches(const Packing& packing, const std::vector<NeighbourPair>& pairs, const ArchRule& rule);

}  // namespace tapsim
