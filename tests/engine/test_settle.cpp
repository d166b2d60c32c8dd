// Settling: every event checked by brute force on small systems; stiff and
// extreme parameters each end (at rest, or with the event budget reported),
// with no NaN and no overlap; analytic configurations (hexagonal crystal,
// column, a disk at rest on the floor).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <cstdio>
#include <string>

#include "SmallScenes.h"
#include "TapCycle.h"

using namespace tapsim;

namespace {

// Largest overlap (in d) of a static packing, and whether all is finite and inside.
double worstOverlap(const DiskSet& ds, const Scene& s) {
    double worst = 0;
    for (int i = 0; i < ds.size(); ++i) {
        const Vec2 p = ds.position[i];
        REQUIRE(std::isfinite(p.x));
        REQUIRE(std::isfinite(p.y));
        worst = std::max({worst, 0.5 * s.d - p.y, 0.5 * s.d - p.x, p.x - (s.box.width - 0.5 * s.d)});
        for (int j = i + 1; j < ds.size(); ++j) worst = std::max(worst, s.d - norm(p - ds.position[j]));
    }
    return worst / s.d;
}

void report(const std::string& name, const SettleStats& st, int n) {
    std::printf("  %-28s events %9lld  stopped outright %5.2f %% (net %5.2f %%)  detached %5.1f %%  slowed %5.1f %%  "
                "net-slowed %5.1f %% of the disks  %s\n",
                name.c_str(), static_cast<long long>(st.events), 100.0 * st.stoppedOutright / n,
                100.0 * st.netStopped / n, 100.0 * st.detachedDisks / n, 100.0 * st.slowedDisks / n,
                100.0 * st.netSlowedDisks / n, st.atRest ? "at rest" : "EVENT BUDGET EXHAUSTED");
}

// Insertion, settling from rest, one tap; checks that each ends and is sound.
void settleAndTap(const std::string& name, const Scene& s, bool mayRunOutOfBudget = false) {
    CAPTURE(name);
    DiskSet ds;
    const auto seed = runSeed(99, 0);
    for (int tap : {-1, 0}) {
        const SettleStats st = tap < 0 ? settleFromInsertion(ds, s, seed) : applyTap(ds, s, seed, tap);
        report(name + (tap < 0 ? " (from rest)" : " (tap)"), st, s.N);
        // every event is of one kind, and a settling that came to rest did so
        // before its budget ran out
        CHECK(st.collisions() + st.shellExits + st.stalePredictions <= st.events);
        if (st.atRest) CHECK(st.events < s.stopping.eventBudget);
        CHECK(st.maxOverlap <= 1e-9 * s.d);
        if (!mayRunOutOfBudget) REQUIRE(st.atRest);
        if (!st.atRest) {
            CHECK(st.events == s.stopping.eventBudget);
            CHECK(st.stillMoving > 0);
            return;
        }
        CHECK(st.stoppedByEnergy + st.stoppedOutright + st.netStopped == s.N);
        CHECK(worstOverlap(ds, s) <= 1e-9);
        for (int i = 0; i < ds.size(); ++i) REQUIRE(norm(ds.velocity[i]) == 0.0);
    }
}

}  // namespace

TEST_CASE("every event checked by brute force: no overlap, no missed collision (N = 62)") {
    for (const Grains& g : {Grains{0.6, 0.4, 0.5, 0.02}, Grains{0.9, 0.2, 0.5, 0.02}, Grains{0.01, 10, 1, 0.02},
                            Grains{0.999, 0.0, -1, 0.02}}) {
        Scene s = smallScene(62);
        s.grains = g;
        DiskSet ds;
        const auto seed = runSeed(5, 1);
        SettleStats all;
        REQUIRE_NOTHROW(all = settleFromInsertion(ds, s, seed, kChecked));
        for (int tap = 0; tap < 3; ++tap) {
            SettleStats st;
            REQUIRE_NOTHROW(st = applyTap(ds, s, seed, tap, kChecked));
            all.diskCollisions += st.diskCollisions, all.obstacleCollisions += st.obstacleCollisions;
            all.wallCollisions += st.wallCollisions, all.shellExits += st.shellExits;
        }
        // every kind of event was checked
        CHECK(all.diskCollisions > 0);
        CHECK(all.obstacleCollisions > 0);
        CHECK(all.wallCollisions > 0);
        CHECK(all.shellExits > 0);
    }
}

TEST_CASE("two sizes and masses, every event checked by brute force (N = 62)") {
    // every other disk smaller (0.7 d) and lighter (mass ~ area); the core
    // takes each disk's own radius, mass and moment of inertia
    Scene s = smallScene(62);
    DiskSet ds;
    const auto seed = runSeed(9, 2);
    settleFromInsertion(ds, s, seed);
    for (int i = 0; i < ds.size(); i += 2) ds.body[i] = Body::homogeneous(0.49, 0.35 * s.d);
    SettleStats st;
    for (int tap = 0; tap < 3; ++tap) REQUIRE_NOTHROW(st = applyTap(ds, s, seed, tap, kChecked));
    CHECK(st.atRest);
    CHECK(st.obstacleCollisions > 0);
    CHECK(st.diskCollisions > 0);
    CHECK(st.wallCollisions > 0);
    CHECK(st.shellExits > 0);
    for (int i = 0; i < ds.size(); ++i)
        for (int j = i + 1; j < ds.size(); ++j)
            REQUIRE(norm(ds.position[i] - ds.position[j]) >= (ds.body[i].radius + ds.body[j].radius) * (1 - 1e-9));
}

TEST_CASE("stiff and extreme cases: one parameter at a time from grains A") {
    std::printf("stiff and extreme cases (N = 1000 unless named; one settling from rest and one tap each)\n");
    for (double eps0 : {0.01, 0.6, 0.9, 0.999, 1.0}) {
        Scene s = standardScene(1000);
        s.grains.eps0 = eps0;
        settleAndTap("eps0 = " + std::to_string(eps0), s, eps0 == 1.0);
    }
    for (double mu : {0.0, 10.0}) {
        Scene s = standardScene(1000);
        s.grains.mu = mu;
        settleAndTap("mu = " + std::to_string(mu), s);
    }
    for (double beta0 : {-1.0, 1.0}) {
        Scene s = standardScene(1000);
        s.grains.beta0 = beta0;
        settleAndTap("beta0 = " + std::to_string(beta0), s);
    }
    for (double xi : {1e-5, 0.5}) {
        Scene s = standardScene(1000);
        s.intensity = {{0, xi}};
        settleAndTap("xi = " + std::to_string(xi), s);
    }
    for (int n : {1, 2, 50}) settleAndTap("N = " + std::to_string(n), standardScene(n));
}

TEST_CASE("elastic smooth disks cannot come to rest: the budget ends settling, reported") {
    Scene s = standardScene(1);
    s.grains = {1.0, 0.0, -1.0, 0.02};
    s.stopping.eventBudget = 10000;
    DiskSet ds({{0.5, 0.5 * s.d + 1.5e-4}}, s.d);  // impact speed 0.017: elastic, above the energy threshold
    const SettleStats st = settleUntilAtRest(ds, geometryOf(s), s.grains, s.stopping);
    CHECK_FALSE(st.atRest);
    CHECK(st.events == 10000);
    CHECK(st.stillMoving == 1);
    CHECK(st.wallCollisions > 4000);
}

TEST_CASE("a disk at rest exactly on the floor stays there") {
    Scene s = standardScene(1);
    DiskSet ds({{0.5, 0.5 * s.d}}, s.d);
    const SettleStats st = settleUntilAtRest(ds, geometryOf(s), s.grains, s.stopping, kChecked);
    CHECK(st.atRest);
    CHECK(st.events <= 2 * s.stopping.quietCollisions);
    CHECK(ds.position[0].x == 0.5);
    CHECK(ds.position[0].y == 0.5 * s.d);
}

TEST_CASE("a vertical column of touching disks comes to rest where it stands") {
    Scene s = standardScene(20);
    std::vector<Vec2> column;
    for (int k = 0; k < 20; ++k) column.push_back({0.5, 0.5 * s.d + k * s.d});
    DiskSet ds(column, s.d);
    const SettleStats st = settleUntilAtRest(ds, geometryOf(s), s.grains, s.stopping, kChecked);
    CHECK(st.atRest);
    CHECK(st.events < 100 * 20);
    for (int k = 0; k < 20; ++k) {
        CHECK(ds.position[k].x == 0.5);
        CHECK(std::fabs(ds.position[k].y - column[k].y) < 1e-12);
    }
}

TEST_CASE("a perfect hexagonal crystal on the floor, every disk in contact, tapped at xi = 1e-5") {
    Scene s = standardScene(0);
    s.intensity = {{0, 1e-5}};
    std::vector<Vec2> crystal;
    for (int row = 0; row < 8; ++row) {
        const double y = 0.5 * s.d + row * std::sqrt(3.0) / 2 * s.d;
        for (double x = 0.5 * s.d + (row % 2) * 0.5 * s.d; x <= s.box.width - 0.5 * s.d; x += s.d)
            crystal.push_back({x, y});
    }
    s.N = static_cast<int>(crystal.size());
    DiskSet ds(crystal, s.d);
    const auto seed = runSeed(3, 0);
    SettleStats st;
    REQUIRE_NOTHROW(st = applyTap(ds, s, seed, 0));
    report("hexagonal crystal, xi = 1e-5", st, s.N);
    CHECK(st.atRest);
    CHECK(st.maxOverlap <= 1e-9 * s.d);
    CHECK(worstOverlap(ds, s) <= 1e-9);
    // so gentle a tap keeps every disk at its lattice site (rows may slide
    // sideways into the gaps at the walls) and the crystal's height
    double moved = 0;
    for (int i = 0; i < s.N; ++i) moved = std::max(moved, norm(ds.position[i] - crystal[i]));
    const double rise = centreOfMassHeight(ds.position) - centreOfMassHeight(crystal);
    std::printf("  largest displacement %.4f d, centre-of-mass rise %.2e d\n", moved / s.d, rise / s.d);
    CHECK(moved < 0.25 * s.d);
    CHECK(std::fabs(rise) < 0.01 * s.d);
}

TEST_CASE("the tap cycle: dilation keeps distances, the kick has zero momentum and bounded speeds") {
    Scene s = standardScene(300);
    RandomStream rng(1, StreamPurpose::Insertion, 0);
    DiskSet ds = randomInsertion(s, 1, rng);
    CHECK(worstOverlap(ds, s) <= 0);
    for (const auto& p : ds.position) CHECK(p.y <= s.fillHeight - 0.5 * s.d);
    const double mean = centreOfMassHeight(ds.position);
    const DiskSet before = ds;
    dilate(ds, 0.05);
    for (int i = 0; i < s.N; ++i) {
        CHECK(ds.position[i].y == doctest::Approx(1.05 * before.position[i].y));
        for (int j = i + 1; j < s.N; ++j)
            REQUIRE(norm(ds.position[i] - ds.position[j]) >= norm(before.position[i] - before.position[j]));
    }
    RandomStream kick(1, StreamPurpose::Kick, 0);
    const DiskSet dilated = ds;
    randomKick(ds, 0.05, mean, KickDistribution::Uniform, kick);
    const double vT = std::sqrt(2 * 0.05 * mean), wT = vT / std::sqrt(kInertiaFactor * 0.25 * s.d * s.d);
    Vec2 p{};
    for (int i = 0; i < s.N; ++i) {
        p += ds.velocity[i];
        CHECK(std::fabs(ds.velocity[i].x) <= 4 * vT);
        CHECK(std::fabs(ds.spin[i]) <= 2 * wT);
    }
    CHECK(norm(p) < 1e-13);

    // The Gaussian kick: zero momentum, the uniform kick's variance 4 v_T^2 / 3 in every
    // component (300 disks: the sample variance is within 8 % at one sigma), and speeds
    // beyond the uniform kick's bound 2 v_T (P(|z| > sqrt 3) = 8 %).
    DiskSet g = dilated;
    RandomStream normalKick(1, StreamPurpose::Kick, 0);
    randomKick(g, 0.05, mean, KickDistribution::Gaussian, normalKick);
    Vec2 q{};
    double vx2 = 0, vy2 = 0, w2 = 0;
    int beyond = 0;
    for (int i = 0; i < s.N; ++i) {
        q += g.velocity[i];
        vx2 += g.velocity[i].x * g.velocity[i].x;
        vy2 += g.velocity[i].y * g.velocity[i].y;
        w2 += g.spin[i] * g.spin[i];
        if (std::fabs(g.spin[i]) > 2 * wT) ++beyond;
    }
    CHECK(norm(q) < 1e-13);
    CHECK(vx2 / s.N == doctest::Approx(4 * vT * vT / 3).epsilon(0.25));
    CHECK(vy2 / s.N == doctest::Approx(4 * vT * vT / 3).epsilon(0.25));
    CHECK(w2 / s.N == doctest::Approx(4 * wT * wT / 3).epsilon(0.25));
    CHECK(beyond > 5);
}
