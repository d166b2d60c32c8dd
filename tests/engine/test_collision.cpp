// The Walton collision rule (paper/model.md, "Collision rule"): exact post-collision
// relations, conservation laws and continuity, disk-disk and disk-wall.
#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>

#include "Grains.h"
#include "Random.h"

using namespace tapsim;

namespace {
const Grains kA{0.6, 0.4, 0.5, 0.02};
const double kD = 0.01784;
const double kQ = kInertiaFactor;
const double kI = kQ * 0.25 * kD * kD;  // m = 1
const Body kDisk = Body::homogeneous(1.0, 0.5 * kD);
const double kRatio = 1 + 1 / kQ;  // M/M_t of equal homogeneous disks and of a disk against a wall

struct Pair {
    Vec2 n, r1, r2, v1, v2;  // n: unit vector from disk 2 to disk 1, r2 = r1 - d n
    double w1, w2;
    // the size of every velocity involved, for roundoff tolerances
    double scale() const { return norm(v1) + norm(v2) + kD * (std::fabs(w1) + std::fabs(w2)); }
};

// Random approaching pair at contact, speeds up to `scale`.
Pair randomPair(RandomStream& rng, double scale) {
    while (true) {
        const double phi = rng.uniform(0, 2 * M_PI);
        Pair p{{std::cos(phi), std::sin(phi)}, {0.5, 0.5}, {},
               {rng.uniform(-scale, scale), rng.uniform(-scale, scale)},
               {rng.uniform(-scale, scale), rng.uniform(-scale, scale)},
               rng.uniform(-scale, scale) / kD, rng.uniform(-scale, scale) / kD};
        p.r2 = p.r1 - kD * p.n;
        if (dot(p.n, p.v1 - p.v2) < 0) return p;
    }
}

double contactSpin(double w1, double w2) { return 0.5 * kD * (w1 + w2); }
}  // namespace

TEST_CASE("restitution: eps(v) continuous at v0, 1 at rest, within (0, 1]") {
    for (double eps0 : {0.01, 0.6, 0.9, 0.999, 1.0}) {
        const Grains g{eps0, 0.4, 0.5, 0.02};
        CHECK(restitution(g, 0.0) == 1.0);
        CHECK(restitution(g, g.v0 * (1 - 1e-12)) == doctest::Approx(eps0).epsilon(1e-10));
        CHECK(restitution(g, g.v0 * (1 + 1e-12)) == doctest::Approx(eps0).epsilon(1e-10));
        for (double v : {1e-9, 1e-4, 0.01, 0.05, 1.0, 100.0}) {
            CHECK(restitution(g, v) > 0.0);
            CHECK(restitution(g, v) <= 1.0);
        }
    }
    // both branches decrease with the impact speed
    CHECK(restitution(kA, 0.001) > restitution(kA, 0.01));
    CHECK(restitution(kA, 0.03) > restitution(kA, 0.3));
}

TEST_CASE("tangential restitution: continuous at the critical angle gamma0 (Eq. 2)") {
    for (double mu : {0.05, 0.4, 10.0}) {
        const Grains g{0.6, mu, 0.5, 0.02};
        const double eps = 0.7, vn = -1.0;
        // cot(gamma0) = -(q/(1+q)) ((1+beta0)/(1+eps)) / mu, and cot(gamma) = vn/|vt|
        const double cot0 = -(kQ / (1 + kQ)) * ((1 + g.beta0) / (1 + eps)) / mu;
        const double vt0 = vn / cot0;
        CHECK(tangentialRestitution(g, eps, vn, vt0 * (1 - 1e-9), kRatio) == doctest::Approx(g.beta0).epsilon(1e-7));
        CHECK(tangentialRestitution(g, eps, vn, vt0 * (1 + 1e-9), kRatio) == doctest::Approx(g.beta0).epsilon(1e-7));
        CHECK(tangentialRestitution(g, eps, vn, vt0 * 2, kRatio) < g.beta0);  // sliding beyond gamma0
        CHECK(tangentialRestitution(g, eps, vn, vt0 * 0.5, kRatio) == g.beta0);  // sticking below
    }
    CHECK(tangentialRestitution({0.6, 0.0, 0.5, 0.02}, 0.6, -1, 1, kRatio) == -1.0);  // no friction: smooth
}

TEST_CASE("disk-disk: exact normal and tangential relations, momenta conserved, energy never rises") {
    RandomStream rng(42, StreamPurpose::Kick, 7);
    for (const Grains& g : {kA, Grains{0.9, 0.2, 0.5, 0.02}, Grains{0.01, 10, 1, 0.02},
                            Grains{1.0, 0.0, -1, 0.02}, Grains{0.999, 0.4, -1, 0.02}}) {
        for (int k = 0; k < 2000; ++k) {
            const Pair p = randomPair(rng, k % 2 ? 0.003 : 0.3);
            const Vec2 n = p.n, t = perp(n);
            const Vec2 vr = p.v1 - p.v2 - contactSpin(p.w1, p.w2) * t;
            const Kick c = collideDisks(g, n, p.v1, p.w1, kDisk, p.v2, p.w2, kDisk);
            const Vec2 v1 = p.v1 + c.dv1, v2 = p.v2 + c.dv2;
            const double w1 = p.w1 + c.dw1, w2 = p.w2 + c.dw2;
            const Vec2 vr2 = v1 - v2 - contactSpin(w1, w2) * t;
            const double eps = restitution(g, -dot(n, vr));
            const double beta = tangentialRestitution(g, eps, dot(n, vr), dot(t, vr), kRatio);
            const double scale = p.scale();
            CHECK(std::fabs(dot(n, vr2) + eps * dot(n, vr)) <= 1e-14 * scale);
            CHECK(std::fabs(dot(t, vr2) + beta * dot(t, vr)) <= 1e-14 * scale);
            // linear momentum (m = 1)
            CHECK(norm((v1 + v2) - (p.v1 + p.v2)) <= 1e-15 * scale);
            // angular momentum about the contact point c = r2 + (d/2) n
            const Vec2 cp = p.r2 + 0.5 * kD * n;
            const double L0 = cross(p.r1 - cp, p.v1) + cross(p.r2 - cp, p.v2) + kI * (p.w1 + p.w2);
            const double L1 = cross(p.r1 - cp, v1) + cross(p.r2 - cp, v2) + kI * (w1 + w2);
            CHECK(std::fabs(L1 - L0) <= 1e-14 * scale * kD);
            // kinetic energy
            const double E0 = 0.5 * (norm2(p.v1) + norm2(p.v2)) + 0.5 * kI * (p.w1 * p.w1 + p.w2 * p.w2);
            const double E1 = 0.5 * (norm2(v1) + norm2(v2)) + 0.5 * kI * (w1 * w1 + w2 * w2);
            CHECK(E1 <= E0 * (1 + 1e-15));
        }
    }
}

TEST_CASE("unequal disks: exact relations, both momenta conserved, energy never rises") {
    // a light small disk against a heavy large one, and a ring-like inertia
    RandomStream rng(17, StreamPurpose::Kick, 9);
    const Body small = Body::homogeneous(1.0, 0.5 * kD), large{3.0, 0.8 * kD, 0.9 * 3.0 * 0.64 * kD * kD};
    for (const Grains& g : {kA, Grains{0.01, 10, 1, 0.02}, Grains{0.999, 0.4, -1, 0.02}}) {
        for (int k = 0; k < 2000; ++k) {
            const Body& b1 = k % 2 ? small : large;
            const Body& b2 = k % 2 ? large : small;
            Pair p = randomPair(rng, k % 3 ? 0.003 : 0.3);
            p.r2 = p.r1 - (b1.radius + b2.radius) * p.n;
            const Vec2 n = p.n, t = perp(n);
            auto vRel = [&](Vec2 v1, Vec2 v2, double w1, double w2) { return v1 - v2 - (b1.radius * w1 + b2.radius * w2) * t; };
            const Kick c = collideDisks(g, n, p.v1, p.w1, b1, p.v2, p.w2, b2);
            const Vec2 v1 = p.v1 + c.dv1, v2 = p.v2 + c.dv2;
            const double w1 = p.w1 + c.dw1, w2 = p.w2 + c.dw2;
            const Vec2 vr = vRel(p.v1, p.v2, p.w1, p.w2), vr2 = vRel(v1, v2, w1, w2);
            const double M = b1.mass * b2.mass / (b1.mass + b2.mass);
            const double Mt = 1 / (1 / b1.mass + 1 / b2.mass + b1.radius * b1.radius / b1.inertia +
                                   b2.radius * b2.radius / b2.inertia);
            const double eps = restitution(g, -dot(n, vr));
            const double beta = tangentialRestitution(g, eps, dot(n, vr), dot(t, vr), M / Mt);
            const double scale = p.scale();
            CHECK(std::fabs(dot(n, vr2) + eps * dot(n, vr)) <= 1e-14 * scale);
            CHECK(std::fabs(dot(t, vr2) + beta * dot(t, vr)) <= 1e-14 * scale);
            CHECK(norm(b1.mass * v1 + b2.mass * v2 - (b1.mass * p.v1 + b2.mass * p.v2)) <= 1e-14 * scale);
            const Vec2 cp = p.r1 - b1.radius * n;  // the contact point
            auto L = [&](Vec2 u1, Vec2 u2, double s1, double s2) {
                return b1.mass * cross(p.r1 - cp, u1) + b2.mass * cross(p.r2 - cp, u2) + b1.inertia * s1 + b2.inertia * s2;
            };
            CHECK(std::fabs(L(v1, v2, w1, w2) - L(p.v1, p.v2, p.w1, p.w2)) <= 1e-14 * scale * kD);
            auto E = [&](Vec2 u1, Vec2 u2, double s1, double s2) {
                return 0.5 * (b1.mass * norm2(u1) + b2.mass * norm2(u2) + b1.inertia * s1 * s1 + b2.inertia * s2 * s2);
            };
            CHECK(E(v1, v2, w1, w2) <= E(p.v1, p.v2, p.w1, p.w2) * (1 + 1e-15));
        }
    }
}

TEST_CASE("disk-disk: swapping the two disks gives the mirrored result") {
    RandomStream rng(3, StreamPurpose::Kick, 1);
    for (int k = 0; k < 200; ++k) {
        const Pair p = randomPair(rng, 0.1);
        const Vec2 n = p.n;
        const Kick a = collideDisks(kA, n, p.v1, p.w1, kDisk, p.v2, p.w2, kDisk);
        const Kick b = collideDisks(kA, -n, p.v2, p.w2, kDisk, p.v1, p.w1, kDisk);
        CHECK(norm(a.dv1 - b.dv2) <= 1e-15);
        CHECK(norm(a.dv2 - b.dv1) <= 1e-15);
        CHECK(a.dw1 == doctest::Approx(b.dw2).epsilon(1e-13));
    }
}

TEST_CASE("disk-wall: exact relations, angular momentum about the contact point, energy") {
    RandomStream rng(5, StreamPurpose::Kick, 2);
    const Vec2 normals[] = {{0, 1}, {1, 0}, {-1, 0}, {0.6, 0.8}};
    for (const Grains& g : {kA, Grains{0.9, 0.2, 0.5, 0.02}, Grains{0.01, 10, 1, 0.02}}) {
        for (int k = 0; k < 2000; ++k) {
            const Vec2 n = normals[k % 4], t = perp(n);
            Vec2 v{rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)};
            if (dot(n, v) >= 0) v = v - 2 * dot(n, v) * n;
            const double w = rng.uniform(-10, 10);
            const Vec2 vr = v - 0.5 * kD * w * t;
            const Kick c = collideWithImmovable(g, n, v, w, kDisk);
            const Vec2 v1 = v + c.dv1;
            const double w1 = w + c.dw1;
            const Vec2 vr2 = v1 - 0.5 * kD * w1 * t;
            const double eps = restitution(g, -dot(n, vr));
            const double beta = tangentialRestitution(g, eps, dot(n, vr), dot(t, vr), kRatio);
            const double scale = norm(v) + kD * std::fabs(w);
            CHECK(std::fabs(dot(n, vr2) + eps * dot(n, vr)) <= 1e-14 * scale);
            CHECK(std::fabs(dot(t, vr2) + beta * dot(t, vr)) <= 1e-14 * scale);
            const Vec2 arm = 0.5 * kD * n;  // centre relative to the contact point
            CHECK(std::fabs(cross(arm, v1) + kI * w1 - cross(arm, v) - kI * w) <= 1e-14 * scale * kD);
            CHECK(norm2(v1) + kI * w1 * w1 <= (norm2(v) + kI * w * w) * (1 + 1e-15));
        }
    }
}

TEST_CASE("a disk sliding to the right on the floor starts spinning clockwise, rolling forward") {
    const Vec2 v{0.05, -0.01};
    const Kick c = collideWithImmovable(kA, {0, 1}, v, 0.0, kDisk);
    CHECK(c.dw1 < 0);      // clockwise (about +z) for motion to +x
    CHECK(c.dv1.x < 0);    // friction slows the sliding
    CHECK(c.dv1.y > 0);    // the floor pushes up
    // rolling without slipping (v_x = -w d/2) is a fixed point of the tangential rule
    const double w = -2 * 0.05 / kD;
    const Kick r = collideWithImmovable(kA, {0, 1}, {0.05, -1e-3}, w, kDisk);
    CHECK(std::fabs(r.dv1.x) < 1e-15);
    CHECK(std::fabs(r.dw1) < 1e-12);
}
