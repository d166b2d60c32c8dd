// Arches on hand-built packings (Arches.h): the support rule and mutual
// stability give exactly the expected sets.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "Arches.h"
#include "Contacts.h"
#include "Lattices.h"

using namespace tapsim;

namespace {
constexpr double kD = 0.1, kWidth = 2.0, kMu = 0.4;

// The point at distance d from p in the direction at `degrees` from the +x axis.
Vec2 touching(Vec2 p, double degrees) {
    const double a = degrees * std::numbers::pi / 180;
    return p + kD * Vec2{std::cos(a), std::sin(a)};
}

ArchAnalysis arches(const std::vector<Vec2>& p) {
    const Packing packing = test::equalDisks(p, kD, kWidth);
    return findArches(packing, neighbourPairs(packing, 1.02), {1.02, kMu});
}
}  // namespace

TEST_CASE("two disks leaning on each other over a gap form one arch of two") {
    // L and R stand on the floor 3.41 d apart; A leans on L at 45 degrees and
    // on B, which touches A side by side and leans on R.
    const Vec2 L{0.5, 0.5 * kD};
    const Vec2 A = touching(L, 45), B = touching(A, 0), R = touching(B, -45);
    const auto a = arches({L, A, B, R});
    REQUIRE(a.arches.size() == 1);
    CHECK(a.arches[0] == std::vector<int>{1, 2});
    CHECK(a.supports[1].left == 0);
    CHECK(a.supports[1].right == 2);
    CHECK(a.supports[2].left == 1);
    CHECK(a.supports[2].right == 3);
    CHECK(a.supports[0].left == kFloor);
    CHECK(a.supports[0].right == kFloor);
    CHECK(a.archOf == std::vector<int>{-1, 0, 0, -1});
    CHECK(a.unsupported == 0);
}

TEST_CASE("a three-disk arch: the keystone rests on its two neighbours, which lean on it") {
    // A leans on L (40 degrees) and on the keystone K, 10 degrees above A's
    // equator (within the friction angle atan 0.4 = 21.8 degrees); K rests on A
    // and C, C leans on K and on R.
    const Vec2 L{0.5, 0.5 * kD};
    const Vec2 A = touching(L, 40), K = touching(A, 10), C = touching(K, -10), R = touching(C, -40);
    const auto a = arches({L, A, K, C, R});
    REQUIRE(a.arches.size() == 1);
    CHECK(a.arches[0] == std::vector<int>{1, 2, 3});
    CHECK(a.supports[2].left == 1);
    CHECK(a.supports[2].right == 3);
    CHECK(a.supports[1].right == 2);
    CHECK(a.supports[3].left == 2);

    // Raised above the friction angle, the keystone can no longer hold A and C
    // up: they have no right (left) support, and there is no arch.
    const Vec2 K2 = touching(A, 30), C2 = touching(K2, -30), R2 = touching(C2, -40);
    const auto steep = arches({L, A, K2, C2, R2});
    CHECK(steep.arches.empty());
    CHECK(steep.unsupported == 2);
    CHECK_FALSE(steep.supports[1].supported());
}

TEST_CASE("a heap has no arch: every disk rests on the two disks beneath it") {
    // Rows of 4, 3, 2, 1 disks, each in the hollows of the row below; the
    // disks of a row also touch side by side, but those contacts are not the
    // lowest on either side.
    std::vector<Vec2> p;
    for (int row = 0; row < 4; ++row)
        for (int k = 0; k < 4 - row; ++k)
            p.push_back({0.5 + (k + 0.5 * row) * kD, 0.5 * kD + row * std::sqrt(3.0) / 2 * kD});
    const auto a = arches(p);
    CHECK(a.arches.empty());
    CHECK(a.unsupported == 0);
    for (int i = 4; i < static_cast<int>(p.size()); ++i) {
        CHECK(p[a.supports[i].left].y < p[i].y);
        CHECK(p[a.supports[i].right].y < p[i].y);
    }
}

TEST_CASE("walls support and floor contacts are found within the contact gap") {
    // A disk against the left wall leaning on a disk on the floor: supported
    // by the wall on the left. Two such leaning pairs make no arch with a wall.
    const Vec2 F{0.5 * kD + 0.8 * kD, 0.5 * kD};
    const Vec2 W{0.5 * kD, F.y + std::sqrt(1 - 0.8 * 0.8) * kD};
    const auto a = arches({F, W});
    CHECK(a.supports[1].left == kLeftWall);
    CHECK(a.supports[1].right == 0);
    CHECK(a.arches.empty());
    // Lifted by 3 % of d the disk no longer touches the floor (contact gap 2 %).
    const auto lifted = arches({Vec2{0.5, 0.53 * kD}});
    CHECK_FALSE(lifted.supports[0].supported());
}
