// Following one arch from snapshot to snapshot (the data of Fig. 6;
// paper/model.md, "Arches"). The arches of each snapshot are those of
// Arches.h, as `analyse` stores them (analysis_arch_members).
//
// Rule: at the first snapshot the largest arch (ties: the lowest arch
// number); at each later snapshot the arch that shares most disks with the
// arch followed at the snapshot before (ties: the larger, then the lower arch
// number; with none shared, simply the largest). A snapshot without arches
// follows none, and the next one, sharing nothing with it, takes its largest.
#pragma once

#include <map>
#include <set>
#include <utility>
#include <vector>

#include "Arches.h"

namespace tapsim {

struct ArchMember {
    int arch = 0;                               // arch number within its snapshot
    int left = kNoSupport, right = kNoSupport;  // its supports (Arches.h codes)
};

// The disks in arches at one snapshot: disk index -> its arch and supports.
using ArchMembers = std::map<int, ArchMember>;

// The members of one arch.
std::set<int> archDisks(const ArchMembers& members, int arch);

// The followed arch's disks at every snapshot (empty where none is followed,
// always so at the first if it has no arch).
std::vector<std::set<int>> followArch(const std::vector<ArchMembers>& snapshots);

// How the arches of one snapshot live on in the next (the study's C10: at low
// intensity an arch lasts many taps, at high intensity arches form and
// vanish): each arch a of `before` is matched to the arch b of `after` of
// largest overlap J = |a ^ b| / |a u b| (Jaccard; 0 if none shares a disk).
// It survives when J >= 1/2: more than half of the disks of the two together
// are the same arch again. The share of arches that survive one tap, s, gives
// a mean lifetime of 1 / (1 - s) taps if each tap ends an arch independently.
struct ArchPersistence {
    int arches = 0;          // arches of `before`
    int survived = 0;        // of them, with J >= 1/2
    double overlapSum = 0;   // sum over them of J
};
ArchPersistence archPersistence(const ArchMembers& before, const ArchMembers& after);

// The mutually stable pairs (i < j, each a support of the other) among the
// given members, in order.
std::vector<std::pair<int, int>> mutuallyStablePairs(const ArchMembers& members, const std::set<int>& disks);

}  // namespace tapsim
