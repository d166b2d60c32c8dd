// The validation tier: the engine run on small systems, against statements of
// physics with their sources (the study: D. Arsenovic et al., Phys. Rev. E 74,
// 061302 (2006); its model as implemented: paper/model.md). Each case
// simulates; none reads a committed result.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "Grains.h"
#include "Laws.h"
#include "Packing.h"
#include "Random.h"
#include "Scene.h"
#include "Settler.h"
#include "TapCycle.h"
#include "Window.h"

using namespace tapsim;

namespace {
const double kD = 0.01784;
const Grains kGrainsA{0.6, 0.4, 0.5, 0.02};

// Eq. 5 of the study, written out here (not the engine's restitution()).
double eq5(const Grains& g, double v) {
    return v <= g.v0 ? 1 - (1 - g.eps0) * std::pow(v / g.v0, 0.2) : g.eps0 * std::pow(v / g.v0, -0.25);
}

// Potential plus kinetic energy (translation and spin) of the disks, m g L.
double mechanicalEnergy(const DiskSet& disks) {
    double e = 0;
    for (int i = 0; i < disks.size(); ++i) {
        const Body& b = disks.body[i];
        const Vec2 v = disks.velocity[i];
        e += b.mass * disks.position[i].y + 0.5 * b.mass * (v.x * v.x + v.y * v.y) +
             0.5 * b.inertia * disks.spin[i] * disks.spin[i];
    }
    return e;
}
}  // namespace

TEST_CASE("one disk dropped on the floor: every bounce height is the closed form of Eq. 5, "
          "h' = eps(sqrt(2 g h))^2 h, in both regimes (the study, Eq. 5; paper/model.md, "
          "\"Velocity-dependent normal restitution\")") {
    // Dropped from rest, no spin: every impact is head-on, so only Eq. 5 acts.
    // The settling is stopped after k events for k = 1, 2, ...: the height of
    // the flight's top, y + v_y^2 / 2g, changes only at a bounce.
    const double r = kD / 2, h0 = 0.3;  // h: the fall of the centre to contact
    StoppingRules rules;
    std::vector<double> heights{h0};
    for (std::int64_t k = 1; heights.size() < 40; ++k) {
        DiskSet disk({{0.5, r + h0}}, kD);
        rules.eventBudget = k;
        const SettleStats st = settleUntilAtRest(disk, Geometry{}, kGrainsA, rules);
        if (st.atRest || st.detachments + st.zenoSlowdowns + st.netSlowdowns > 0) break;  // other rules act
        REQUIRE(st.diskCollisions + st.obstacleCollisions == 0);
        const double vy = disk.velocity[0].y, top = disk.position[0].y + vy * vy / 2 - r;
        CHECK(disk.position[0].x == 0.5);  // straight up and down
        if (std::fabs(top - heights.back()) > 1e-12 * heights.back()) heights.push_back(top);
    }
    // the impacts span both branches of Eq. 5: above v0 (plastic) and below (viscoelastic)
    REQUIRE(heights.size() >= 8);
    CHECK(std::sqrt(2 * heights.front()) > 10 * kGrainsA.v0);
    CHECK(std::sqrt(2 * heights[heights.size() - 2]) < kGrainsA.v0);
    for (std::size_t n = 0; n + 1 < heights.size(); ++n) {
        CAPTURE(n);
        const double eps = eq5(kGrainsA, std::sqrt(2 * heights[n]));
        CHECK(heights[n + 1] == doctest::Approx(eps * eps * heights[n]).epsilon(1e-9));
    }
}

TEST_CASE("a packing's energy balance over one tap: the dilation adds m g xi sum y exactly, the kick about "
          "4 <dEp> per disk, the settling dissipates it all and never adds energy (the study, Sec. II; "
          "paper/model.md, \"One tap\")") {
    Scene s;  // the study's: 1000 disks of grains A at 3 %
    s.grains = kGrainsA;
    s.intensity = {{0, 0.03}};
    const auto seed = runSeed(7, 0);
    DiskSet packed;
    REQUIRE(settleFromInsertion(packed, s, seed).atRest);
    REQUIRE(applyTap(packed, s, seed, 0).atRest);
    const double before = mechanicalEnergy(packed), meanY = centreOfMassHeight(packed.position);
    const double dEp = s.xiAt(1) * meanY;  // <dEp> = m g xi <y>, m = g = 1

    DiskSet disks = packed;
    dilate(disks, s.xiAt(1));
    CHECK(mechanicalEnergy(disks) - before == doctest::Approx(s.N * dEp).epsilon(1e-9));
    const double dilated = mechanicalEnergy(disks);
    RandomStream rng(seed, StreamPurpose::Kick, 1);
    randomKick(disks, s.xiAt(1), meanY, s.kick, rng);
    // uniform in [-2 v_T, 2 v_T]: <v^2> = 4 v_T^2 / 3 per component and for the
    // spin, so 8/3 <dEp> of translation (less the centre of mass) and 4/3 of
    // spin per disk; one kick's sum of 3000 squares scatters by about 1.6 %
    const double kick = mechanicalEnergy(disks) - dilated;
    CHECK(kick == doctest::Approx(4 * s.N * dEp).epsilon(0.07));
    const double injected = dilated + kick;

    // The settling from that kick, stopped after ever more events: the
    // mechanical energy never rises, and at rest the packing has kept less
    // than what was put in.
    StoppingRules rules = s.stopping;
    DiskSet atRest = disks;
    const SettleStats full = settleUntilAtRest(atRest, geometryOf(s), s.grains, rules);
    REQUIRE(full.atRest);
    double previous = injected;
    for (int part = 1; part <= 8; ++part) {
        DiskSet partial = disks;
        rules.eventBudget = full.events * part / 9;
        settleUntilAtRest(partial, geometryOf(s), s.grains, rules);
        const double e = mechanicalEnergy(partial);
        CAPTURE(part);
        CHECK(e <= previous * (1 + 1e-12));
        CHECK(e > mechanicalEnergy(atRest));
        previous = e;
    }
    const double final = mechanicalEnergy(atRest);
    for (int i = 0; i < atRest.size(); ++i) REQUIRE(norm2(atRest.velocity[i]) + atRest.spin[i] * atRest.spin[i] == 0);
    CHECK(final < previous);
    // what went in was dissipated: the rest packing lies within a small part
    // of the injected energy of where it was (tapping compacts or loosens it
    // by far less than it is given)
    CHECK(std::fabs(final - before) < 0.2 * (injected - before));
}

TEST_CASE("a pile under 30 taps at 3 % compacts: rho rises by more than its error, and the "
          "Mittag-Leffler law fits it with 0 < alpha <= 1 (Knight et al., Phys. Rev. E 51, 3957 (1995); "
          "the study, Eqs. 6 and 8 and Fig. 1)") {
    // The study's pile (1000 disks, a box 1 wide) of grains B, 4 runs of 30
    // taps: a pile far smaller than a curve of the study (8 runs of 200-2000
    // taps). Grains A at 3 % still rise about linearly at tap 30 (their slow
    // start), so that no relaxation law is resolved in 30 taps; B relax
    // within them. The Mittag-Leffler fit is made as the figures make it
    // (from tap 5, rho_0 the measured rho(0): fit/Laws.h).
    Scene s;
    s.grains = {0.9, 0.2, 0.5, 0.02};
    s.intensity = {{0, 0.03}};
    const int taps = 30, runs = 4;
    std::vector<DataPoint> points;
    std::vector<double> rise;  // per run: mean rho over taps 21-30 less rho(0)
    for (int run = 0; run < runs; ++run) {
        const auto seed = runSeed(31, static_cast<std::uint64_t>(run));
        DiskSet disks;
        REQUIRE(settleFromInsertion(disks, s, seed).atRest);
        double rho0 = 0, late = 0;
        for (int tap = 0; tap <= taps; ++tap) {
            REQUIRE(applyTap(disks, s, seed, tap).atRest);
            const Packing packing{disks.position, disks.body, disks.species, geometryOf(s), s.d};
            const BulkWindow w = bulkWindow(packing, WindowRule{});
            REQUIRE(w.rect.yHi > w.rect.yLo);
            const double rho = packingFraction(packing, w.rect).rho;
            points.push_back({std::to_string(run), double(tap), rho, std::nullopt});
            if (tap == 0) rho0 = rho;
            if (tap > taps - 10) late += rho / 10;
        }
        rise.push_back(late - rho0);
    }
    double mean = 0, var = 0;
    for (double x : rise) mean += x / runs;
    for (double x : rise) var += (x - mean) * (x - mean) / (runs - 1);
    const double sem = std::sqrt(var / runs);
    CAPTURE(mean);
    CAPTURE(sem);
    CHECK(mean > 3 * sem);

    FitOptions options;
    options.bootstrapReplicas = 0;
    const FitReport fit = fitLaw("mittag-leffler", points, options);
    REQUIRE_MESSAGE(fit.converged, fit.message);
    const double alpha = fit.parameter("alpha").value;
    CAPTURE(alpha);
    CHECK(alpha > 0);
    CHECK(alpha <= 1);
    CHECK(fit.parameter("rho_inf").value > fit.parameter("rho_0").value);
}
TEST_CASE("Coulomb's law at every impact: |tangential impulse| <= mu |normal impulse|, equal when sliding "
          "(Walton's rule: O. R. Walton, in Particulate Two-Phase Flow (1993); Herbst, Huthmann & Zippelius, "
          "Granular Matter 2, 211 (2000))") {
    RandomStream rng(11, StreamPurpose::Kick, 0);
    int sliding = 0, sticking = 0;
    for (const Grains& g : {Grains{0.6, 0.4, 0.5, 0.02}, Grains{0.9, 0.2, 0.5, 0.02}}) {
        for (int k = 0; k < 4000; ++k) {
            const double phi = rng.uniform(0, 2 * std::numbers::pi);
            const Vec2 n{std::cos(phi), std::sin(phi)}, t = perp(n);
            Vec2 v{rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)};
            if (dot(n, v) >= 0) v = v - 2 * dot(n, v) * n;
            const double w = rng.uniform(-20, 20);
            const Body b = Body::homogeneous(1, kD / 2);  // m = 1: impulses are velocity changes
            const Kick c = collideWithImmovable(g, n, v, w, b);
            const double jn = std::fabs(dot(n, c.dv1)), jt = std::fabs(dot(t, c.dv1));
            const Vec2 vr = v - b.radius * w * t;
            const double eps = restitution(g, -dot(n, v));
            // M / M_t of a disk against an immovable body: 1 + m R^2 / I = 1 + 1/q
            const double massRatio = 1 + b.mass * b.radius * b.radius / b.inertia;
            const bool slides = tangentialRestitution(g, eps, dot(n, vr), dot(t, vr), massRatio) < g.beta0;
            CHECK(jt <= g.mu * jn * (1 + 1e-12) + 1e-15);
            if (slides) {
                ++sliding;
                CHECK(jt == doctest::Approx(g.mu * jn).epsilon(1e-12));
            } else {
                ++sticking;
            }
        }
    }
    CHECK(sliding > 100);  // both regimes were sampled
    CHECK(sticking > 100);
}

TEST_CASE("restitution power laws: 1 - eps ~ v^(1/5) for slow impacts (viscoelastic: Brilliantov, Spahn, "
          "Hertzsch & Poeschel, Phys. Rev. E 53, 5382 (1996)), eps ~ v^(-1/4) for fast ones (plastic: "
          "Thornton & Ning, Powder Technol. 99, 154 (1998)); Eq. 5 of the study") {
    const Grains g{0.6, 0.4, 0.5, 0.02};
    for (double v : {1e-3, 4e-3, 0.01}) {
        // speeds 32 times smaller: 1 - eps 32^(1/5) = 2 times smaller
        CHECK((1 - restitution(g, v)) / (1 - restitution(g, v / 32)) == doctest::Approx(2.0).epsilon(1e-12));
    }
    for (double v : {0.03, 0.1, 1.0}) {
        // speeds 16 times larger: eps 16^(1/4) = 2 times smaller
        CHECK(restitution(g, v) / restitution(g, 16 * v) == doctest::Approx(2.0).epsilon(1e-12));
    }
}

