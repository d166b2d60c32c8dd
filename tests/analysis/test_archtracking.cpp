// The rule that follows one arch from snapshot to snapshot (ArchTracking.h),
// on hand-made arch memberships.
#include <doctest/doctest.h>

#include "ArchTracking.h"

using namespace tapsim;

namespace {
// Arch members of one snapshot: each arch a list of disks (supports left unset).
ArchMembers snapshot(const std::vector<std::vector<int>>& arches) {
    ArchMembers m;
    for (int a = 0; a < static_cast<int>(arches.size()); ++a)
        for (int disk : arches[a]) m[disk] = {a, kNoSupport, kNoSupport};
    return m;
}
}  // namespace

TEST_CASE("following: first the largest arch, then the one sharing most disks, ties to the larger") {
    const std::vector<ArchMembers> snapshots = {
        snapshot({{1, 2}, {5, 6, 7}, {8, 9, 10}}),  // two largest: the lower number, {5, 6, 7}
        snapshot({{5, 6, 20}, {7, 30, 31, 32}}),    // two shared beat one shared in a larger arch
        snapshot({{5, 40}, {6, 41, 42}}),           // one shared each: the larger
        snapshot({}),                               // no arch: none followed
        snapshot({{50, 51}, {60, 61, 62}}),         // nothing shared (with nothing): the largest
        snapshot({{60, 70}, {61, 71}}),             // ties in shared and size: the lower number
    };
    const auto f = followArch(snapshots);
    REQUIRE(f.size() == snapshots.size());
    CHECK(f[0] == std::set<int>{5, 6, 7});
    CHECK(f[1] == std::set<int>{5, 6, 20});
    CHECK(f[2] == std::set<int>{6, 41, 42});
    CHECK(f[3].empty());
    CHECK(f[4] == std::set<int>{60, 61, 62});
    CHECK(f[5] == std::set<int>{60, 70});
    CHECK(followArch({snapshot({})})[0].empty());
}

TEST_CASE("mutually stable pairs: each a support of the other, among the given disks only") {
    ArchMembers m;
    m[1] = {0, kFloor, 2};
    m[2] = {0, 1, 3};
    m[3] = {0, 2, kRightWall};
    m[4] = {1, 3, kFloor};  // leans on 3, which does not lean on it
    CHECK(mutuallyStablePairs(m, {1, 2, 3, 4}) == std::vector<std::pair<int, int>>{{1, 2}, {2, 3}});
    CHECK(mutuallyStablePairs(m, {1, 3}).empty());
    CHECK(archDisks(m, 0) == std::set<int>{1, 2, 3});
}

TEST_CASE("persistence: each arch matched to the arch of largest overlap after the tap, surviving at J >= 1/2") {
    const ArchMembers before = snapshot({{1, 2, 3, 4}, {10, 11}, {20, 21, 22}, {30, 31}});
    const ArchMembers after = snapshot({{1, 2, 3, 4},     // the first unchanged: J = 1
                                        {10, 12},         // the second: J = 1/3
                                        {20, 21, 23, 24}, // the third: J = 2/5
                                        {30, 31, 32}});   // the fourth grown by one: J = 2/3
    const ArchPersistence p = archPersistence(before, after);
    CHECK(p.arches == 4);
    CHECK(p.survived == 2);
    CHECK(p.overlapSum == doctest::Approx(1.0 + 1.0 / 3 + 0.4 + 2.0 / 3).epsilon(1e-15));
    // nothing after: every arch gone; nothing before: no arch to count
    const ArchPersistence gone = archPersistence(before, snapshot({}));
    CHECK(gone.arches == 4);
    CHECK(gone.survived == 0);
    CHECK(gone.overlapSum == 0.0);
    CHECK(archPersistence(snapshot({}), after).arches == 0);
    // an arch split in two halves: its best match holds half of it, J = 1/2, which survives
    const ArchPersistence split = archPersistence(snapshot({{1, 2, 3, 4}}), snapshot({{1, 2}, {3, 4}}));
    CHECK(split.survived == 1);
    CHECK(split.overlapSum == doctest::Approx(0.5).epsilon(1e-15));
}
