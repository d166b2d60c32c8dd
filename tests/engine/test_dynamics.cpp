// Contact-time kernels against closed forms and against dense sampling.
#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>

#include "Dynamics.h"
#include "Random.h"

using namespace tapsim;

namespace {
const double kD = 0.01784;
const Dynamics kDyn;
double obstacleContactTime(Vec2 dr, Vec2 dv, double d, double horizon) { return kDyn.obstacleContact(dr, dv, d, horizon); }

// Distance minus d of a moving disk from a stopped one after time s.
double obstacleGap(Vec2 dr, Vec2 dv, double s) {
    return norm(dr + s * dv - Vec2{0, 0.5 * s * s}) - kD;
}
}  // namespace

TEST_CASE("pair: head-on approach, contact now, separation, a miss") {
    CHECK(Dynamics::pairContact({2 * kD, 0}, {-1, 0}, kD) == doctest::Approx(kD).epsilon(1e-15));
    CHECK(Dynamics::pairContact({kD, 0}, {-1, 0}, kD) == 0.0);                 // touching, approaching
    CHECK(Dynamics::pairContact({kD * (1 - 1e-15), 0}, {-1, 0}, kD) == 0.0);   // roundoff overlap
    CHECK(Dynamics::pairContact({kD, 0}, {1, 0}, kD) == kNever);               // touching, separating
    CHECK(Dynamics::pairContact({2 * kD, 0}, {0, 1}, kD) == kNever);           // parallel
    CHECK(Dynamics::pairContact({2 * kD, 1.01 * kD}, {-1, 0}, kD) == kNever);  // passes by
    // grazing at offset b < d: contact when |x| = sqrt(d^2 - b^2)
    const double b = 0.6 * kD;
    CHECK(Dynamics::pairContact({3 * kD, b}, {-1, 0}, kD) ==
          doctest::Approx(3 * kD - std::sqrt(kD * kD - b * b)).epsilon(1e-14));
}

TEST_CASE("walls and box sides: free fall, hop from contact, straight flight, a lid") {
    const PlaneWall floor{{0, 1}, 0.0}, left{{1, 0}, 0.0}, lid{{0, -1}, -1.0};
    const double R = 0.5 * kD;
    // dropped from rest: h = t^2/2
    CHECK(kDyn.wallContact(floor, {0.5, R + 0.5}, {0, 0}, R) == doctest::Approx(1.0).epsilon(1e-15));
    CHECK(kDyn.wallContact(floor, {0.5, R}, {0, -0.3}, R) == 0.0);   // touching, approaching
    CHECK(kDyn.wallContact(floor, {0.5, R}, {0, 0}, R) == 0.0);      // at rest on it: now
    CHECK(kDyn.wallContact(floor, {0.5, R}, {0, 0.3}, R) == doctest::Approx(0.6).epsilon(1e-15));  // hop: 2 v/g
    CHECK(kDyn.wallContact(floor, {0.5, R - 1e-17}, {0, 1e-9}, R) == doctest::Approx(2e-9).epsilon(1e-12));
    CHECK(kDyn.wallContact(floor, {0.5, R + 1e-3}, {0, -0.5}, R) ==
          doctest::Approx(-0.5 + std::sqrt(0.25 + 2e-3)).epsilon(1e-13));
    // side wall: straight flight, never when leaving, now in contact
    CHECK(kDyn.wallContact(left, {R + 0.2, 0.5}, {-0.5, 0}, R) == doctest::Approx(0.4));
    CHECK(kDyn.wallContact(left, {R + 0.2, 0.5}, {0.5, 0}, R) == kNever);
    CHECK(kDyn.wallContact(left, {R - 1e-18, 0.5}, {-0.5, 0}, R) == 0.0);
    CHECK(kDyn.wallContact(left, {R, 0.5}, {0, 0}, R) == kNever);  // at rest beside it: gravity is parallel
    // a lid at y = 1: reached only if the apex is above it
    CHECK(kDyn.wallContact(lid, {0.5, 0.5}, {0, 0.2}, R) == kNever);  // apex at 0.52
    const double gap = 1.0 - R - 0.9;
    CHECK(kDyn.wallContact(lid, {0.5, 0.9}, {0, 0.5}, R) ==
          doctest::Approx(0.5 - std::sqrt(0.25 - 2 * gap)).epsilon(1e-13));
    // the box [0, 1]^2 from its centre: falling out of its floor after 1, or out of a side first
    CHECK(kDyn.boxExit({0.5, 0.5}, {0, 0}, {0, 0}, {1, 1}) == doctest::Approx(1.0).epsilon(1e-15));
    CHECK(kDyn.boxExit({0.5, 0.5}, {2, 0}, {0, 0}, {1, 1}) == doctest::Approx(0.25).epsilon(1e-15));
    // up by 0.32 only (apex below the top), then down through the floor
    CHECK(kDyn.boxExit({0.5, 0.5}, {0, 0.8}, {0, 0}, {1, 1}) == doctest::Approx(0.8 + std::sqrt(0.64 + 1.0)).epsilon(1e-13));
    // up through its top: rise by 0.5 at 1.2: t = 1.2 - sqrt(1.44 - 1)
    CHECK(kDyn.boxExit({0.5, 0.5}, {0, 1.2}, {0, 0}, {1, 1}) == doctest::Approx(1.2 - std::sqrt(0.44)).epsilon(1e-13));
}

TEST_CASE("firstZero: the smallest positive root of gap + u t + a t^2/2, sampled") {
    RandomStream rng(23, StreamPurpose::Kick, 4);
    for (int k = 0; k < 20000; ++k) {
        const double gap = rng.uniform(0, 1), u = rng.uniform(-2, 2), a = k % 3 == 0 ? 0.0 : rng.uniform(-3, 3);
        const double t = firstZero(gap, u, a);
        auto x = [&](double s) { return gap + u * s + 0.5 * a * s * s; };
        if (t == kNever) {
            // never: then x stays positive (checked densely up to t = 10)
            for (int s = 1; s <= 1000; ++s) REQUIRE(x(0.01 * s) > 0);
            continue;
        }
        CHECK(std::fabs(x(t)) <= 1e-14 * (1 + std::fabs(u) * t + std::fabs(a) * t * t));
        for (int s = 1; s < 100; ++s) REQUIRE(x(t * s / 100.0) > -1e-14);  // no earlier crossing
    }
}

TEST_CASE("obstacle: dropping onto a stopped disk, and a tiny hop on top of it") {
    // directly above, gap h, at rest: contact after sqrt(2 h)
    const double h = 0.003;
    CHECK(obstacleContactTime({0, kD + h}, {0, 0}, kD, 1.0) == doctest::Approx(std::sqrt(2 * h)).epsilon(1e-13));
    // resting on top with upward speed u: back after exactly 2u
    for (double u : {1e-2, 1e-6, 1e-10, 1e-13}) {
        CHECK(obstacleContactTime({0, kD}, {0, u}, kD, 1.0) == doctest::Approx(2 * u).epsilon(1e-9));
    }
    // on top, at rest or moving into it: now
    CHECK(obstacleContactTime({0, kD}, {0, 0}, kD, 1.0) == 0.0);
    CHECK(obstacleContactTime({0, kD}, {0, -1e-3}, kD, 1.0) == 0.0);
    // beside it at the same height, at rest: it falls away, never touching
    CHECK(obstacleContactTime({kD, 0}, {0, 0}, kD, 1.0) == kNever);
    // beyond the horizon
    CHECK(obstacleContactTime({0, kD + h}, {0, 0}, kD, 0.5 * std::sqrt(2 * h)) == kNever);
}

TEST_CASE("obstacle: the first root agrees with dense sampling of the parabola") {
    RandomStream rng(11, StreamPurpose::Kick, 0);
    int hits = 0;
    for (int k = 0; k < 20000; ++k) {
        const double phi = rng.uniform(0, 2 * M_PI), dist = kD * rng.uniform(1.0001, 2.5);
        const Vec2 dr = dist * Vec2{std::cos(phi), std::sin(phi)};
        const Vec2 dv{rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)};
        const double horizon = 0.2;
        const double t = obstacleContactTime(dr, dv, kD, horizon);
        // sampled first crossing, then bisected on the sample interval
        const int samples = 20000;
        double found = kNever;
        for (int s = 1; s <= samples; ++s) {
            const double a = horizon * (s - 1) / samples, b = horizon * s / samples;
            if (obstacleGap(dr, dv, b) <= 0) {
                double lo = a;
                found = b;
                for (int it = 0; it < 200; ++it) {
                    const double m = 0.5 * (lo + found);
                    if (obstacleGap(dr, dv, m) <= 0) found = m; else lo = m;
                }
                break;
            }
        }
        if (found == kNever) {
            // no sampled crossing: the kernel may only report a grazing one
            if (t != kNever) CHECK(std::fabs(obstacleGap(dr, dv, t)) < 1e-12);
            continue;
        }
        ++hits;
        REQUIRE(t != kNever);
        CHECK(t == doctest::Approx(found).epsilon(1e-9));
        CHECK(std::fabs(obstacleGap(dr, dv, t)) < 1e-14);
    }
    CHECK(hits > 1000);
}
