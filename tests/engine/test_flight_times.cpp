// Contact-time kernels against closed forms and against dense sampling.
#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>

#include "FlightTimes.h"
#include "Random.h"

using namespace tapsim;

namespace {
const double kD = 0.01784;

// Distance minus d of a moving disk from a stopped one after time s.
double obstacleGap(Vec2 dr, Vec2 dv, double s) {
    return norm(dr + s * dv - Vec2{0, 0.5 * s * s}) - kD;
}
}  // namespace

TEST_CASE("pair: head-on approach, contact now, separation, a miss") {
    CHECK(pairContactTime({2 * kD, 0}, {-1, 0}, kD) == doctest::Approx(kD).epsilon(1e-15));
    CHECK(pairContactTime({kD, 0}, {-1, 0}, kD) == 0.0);                 // touching, approaching
    CHECK(pairContactTime({kD * (1 - 1e-15), 0}, {-1, 0}, kD) == 0.0);   // roundoff overlap
    CHECK(pairContactTime({kD, 0}, {1, 0}, kD) == kNever);               // touching, separating
    CHECK(pairContactTime({2 * kD, 0}, {0, 1}, kD) == kNever);           // parallel
    CHECK(pairContactTime({2 * kD, 1.01 * kD}, {-1, 0}, kD) == kNever);  // passes by
    // grazing at offset b < d: contact when |x| = sqrt(d^2 - b^2)
    const double b = 0.6 * kD;
    CHECK(pairContactTime({3 * kD, b}, {-1, 0}, kD) ==
          doctest::Approx(3 * kD - std::sqrt(kD * kD - b * b)).epsilon(1e-14));
}

TEST_CASE("floor and walls: free fall, hop from contact, straight flight") {
    CHECK(fallTime(0.5, 0.0) == doctest::Approx(1.0).epsilon(1e-15));  // h = t^2/2
    CHECK(fallTime(0.0, -0.3) == 0.0);
    CHECK(fallTime(0.0, 0.3) == doctest::Approx(0.6).epsilon(1e-15));  // up and back: 2 v/g
    CHECK(floorContactTime(-1e-17, 1e-9) == doctest::Approx(2e-9).epsilon(1e-12));
    CHECK(floorContactTime(0.0, 0.0) == 0.0);  // at rest exactly on the floor: now
    CHECK(floorContactTime(1e-3, -0.5) == doctest::Approx(-0.5 + std::sqrt(0.25 + 2e-3) + 0.0).epsilon(1e-13));
    CHECK(riseTime(0.1, 0.2) == kNever);  // apex at 0.02
    CHECK(riseTime(0.01, 0.2) == doctest::Approx(0.2 - std::sqrt(0.04 - 0.02)).epsilon(1e-14));
    CHECK(wallContactTime(0.2, 0.5) == doctest::Approx(0.4));
    CHECK(wallContactTime(0.2, -0.5) == kNever);
    CHECK(wallContactTime(-1e-18, 0.5) == 0.0);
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
