// The system beyond equal disks between walls (engine/System.h): a mixture's
// insertion (its counts, no overlap, determinism) and bodies (one material,
// mean mass 1), continuous size distributions, periodic sides (a disk across
// the seam, pairs touching across it, against a brute-force check with the
// images), a rough floor (a disk comes to rest in a notch of its row, at the
// height the geometry gives), and every event of each checked by brute force.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "SmallScenes.h"
#include "System.h"
#include "TapCycle.h"

using namespace tapsim;

namespace {

// smallScene with a taller insertion box: 41 % of it filled, room for a rough floor and wider disks.
Scene baseScene(int n) {
    Scene s = smallScene(n);
    s.fillHeight *= 1.2;
    return s;
}

// A rough floor of fixed disks of diameter floorD, spacing apart, with the
// insertion box raised by the floor's height.
Scene onRoughFloor(Scene s, double floorD, double spacing) {
    s.box.roughFloor = true;
    s.box.floorD = floorD;
    s.box.floorSpacing = spacing;
    s.fillHeight += floorD;
    return s;
}

// The O'Hern mixture: half the disks 1.4 times the diameter of the others.
Scene mixtureScene(int n) {
    Scene s = baseScene(n);
    const double small = 0.0149;
    s.sizes.kind = SizeKind::Species;
    s.sizes.species = {{small, 0.5}, {1.4 * small, 0.5}};
    s.d = 0.5 * small + 0.5 * 1.4 * small;
    s.fillHeight *= 1.5;  // the same share of the insertion box as baseScene's equal disks
    return s;
}

// Largest overlap of a static packing relative to the pair's sum of radii,
// over every pair and, between periodic sides, every pair's images x +- width
// (brute force: nothing of the engine's minimum image is used); with the
// walls, the floor and a rough floor's disks. Requires finite positions, x
// in [0, width) between periodic sides.
double worstOverlap(const DiskSet& ds, const Geometry& g) {
    double worst = 0;
    for (int i = 0; i < ds.size(); ++i) {
        const Vec2 p = ds.position[i];
        const double r = ds.body[i].radius;
        REQUIRE(std::isfinite(p.x));
        REQUIRE(std::isfinite(p.y));
        worst = std::max(worst, (r - p.y) / r);
        if (g.periodic()) {
            CHECK(p.x >= 0.0);
            CHECK(p.x < g.width);
        } else {
            worst = std::max({worst, (r - p.x) / r, (p.x + r - g.width) / r});
        }
        for (Vec2 f : g.floorDisks) worst = std::max(worst, (r + g.floorRadius - norm(p - f)) / (r + g.floorRadius));
        for (int j = i + 1; j < ds.size(); ++j) {
            const double sigma = r + ds.body[j].radius;
            for (int k = g.periodic() ? -1 : 0; k <= (g.periodic() ? 1 : 0); ++k)
                worst = std::max(worst, (sigma - norm(p - ds.position[j] + Vec2{k * g.width, 0})) / sigma);
        }
    }
    return worst;
}

// Pairs in contact (closer than 1.02 of their sum of radii, the analysis' default cut-off) only
// through an image across the seam.
int contactsAcrossTheSeam(const DiskSet& ds, const Geometry& g) {
    int n = 0;
    for (int i = 0; i < ds.size(); ++i)
        for (int j = i + 1; j < ds.size(); ++j) {
            const double sigma = ds.body[i].radius + ds.body[j].radius;
            const Vec2 dr = ds.position[i] - ds.position[j];
            const double image = std::min(norm(dr + Vec2{g.width, 0}), norm(dr - Vec2{g.width, 0}));
            if (norm(dr) > 2 * sigma && image < 1.02 * sigma) ++n;
        }
    return n;
}

// Settling from insertion and three taps, every event checked.
void settleAndTap(const Scene& s, std::uint64_t seed, DiskSet& ds) {
    SettleStats st;
    REQUIRE_NOTHROW(st = settleFromInsertion(ds, s, seed, kChecked));
    CHECK(st.atRest);
    CHECK(worstOverlap(ds, geometryOf(s)) < 1e-9);
    for (int tap = 0; tap < 3; ++tap) {
        REQUIRE_NOTHROW(st = applyTap(ds, s, seed, tap, kChecked));
        CHECK(st.atRest);
        CHECK(worstOverlap(ds, geometryOf(s)) < 1e-9);
    }
}

}  // namespace

TEST_CASE("a mixture is inserted in its fractions, without overlap, the same for the same seed") {
    Scene s = mixtureScene(101);
    RandomStream a(7, StreamPurpose::Insertion, 0), b(7, StreamPurpose::Insertion, 0);
    const DiskSet one = randomInsertion(s, 7, a), two = randomInsertion(s, 7, b);
    CHECK(one.position.size() == 101);
    const int large = static_cast<int>(std::count(one.species.begin(), one.species.end(), 1));
    CHECK(large == 50);  // 50.5 each: the one left over goes to the first of the tied remainders
    CHECK(worstOverlap(one, geometryOf(s)) <= 0);
    for (int i = 0; i < one.size(); ++i) {
        CHECK(one.position[i].x == two.position[i].x);
        CHECK(one.position[i].y == two.position[i].y);
        CHECK(one.species[i] == two.species[i]);
        CHECK(one.body[i].radius == 0.5 * s.sizes.species[one.species[i]].d);
        CHECK(one.position[i].y <= s.fillHeight - one.body[i].radius);
    }
    RandomStream c(8, StreamPurpose::Insertion, 0);
    CHECK(randomInsertion(s, 8, c).species != one.species);
    // one material: mass over area the same for both, mean mass 1 over the distribution
    const Body small = bodyOf(s, s.sizes.species[0].d), big = bodyOf(s, s.sizes.species[1].d);
    CHECK(big.mass / small.mass == doctest::Approx(1.96).epsilon(1e-14));
    CHECK(0.5 * small.mass + 0.5 * big.mass == doctest::Approx(1.0).epsilon(1e-14));
    CHECK(big.inertia == doctest::Approx(0.5 * big.mass * big.radius * big.radius).epsilon(1e-15));
    // equal disks weigh exactly 1
    CHECK(bodyOf(baseScene(10), 0.01784).mass == 1.0);
}

TEST_CASE("continuous sizes: the drawn diameters have the stated mean and dispersity, within their bounds") {
    for (SizeKind kind : {SizeKind::Uniform, SizeKind::Gaussian}) {
        Scene s = baseScene(20'000);
        s.sizes.kind = kind;
        s.sizes.dispersity = 0.05;
        const DrawnSizes z = drawSizes(s, 3);
        const double n = static_cast<double>(z.diameter.size());
        const double mean = std::accumulate(z.diameter.begin(), z.diameter.end(), 0.0) / n;
        double var = 0;
        for (double x : z.diameter) var += (x - mean) * (x - mean);
        const double sd = std::sqrt(var / (n - 1));
        CAPTURE(static_cast<int>(kind));
        // standard errors: of the mean sd / sqrt(n) = 3.5e-4 d; of the sd about sd / sqrt(2 n) = 5e-3 of it
        CHECK(std::fabs(mean / s.d - 1.0) < 4 * 0.05 / std::sqrt(n));
        CHECK(std::fabs(sd / (0.05 * s.d) - 1.0) < 0.03);
        CHECK(*std::max_element(z.diameter.begin(), z.diameter.end()) <= largestDiameter(s));
        const double lowest = 2 * s.d - largestDiameter(s);  // the bounds are symmetric about d
        CHECK(*std::min_element(z.diameter.begin(), z.diameter.end()) >= lowest * (1 - 1e-15));
        CHECK(meanSquareDiameter(s) == doctest::Approx(s.d * s.d * 1.0025).epsilon(1e-15));
    }
}

TEST_CASE("a mixture, a periodic box and a rough floor settle and tap with every event checked by brute force") {
    SUBCASE("mixture between walls") {
        DiskSet ds;
        settleAndTap(mixtureScene(50), 11, ds);
    }
    SUBCASE("periodic sides: pairs touch across the seam") {
        Scene s = baseScene(50);
        s.box.sides = Sides::Periodic;
        DiskSet ds;
        settleAndTap(s, 12, ds);
        CHECK(contactsAcrossTheSeam(ds, geometryOf(s)) > 0);
    }
    SUBCASE("rough floor") {
        const Scene base = baseScene(50);
        DiskSet ds;
        settleAndTap(onRoughFloor(base, 1.3 * base.d, 1.7 * base.d), 13, ds);
    }
    SUBCASE("a polydisperse mixture between periodic sides on a rough floor") {
        Scene s = onRoughFloor(baseScene(50), 0.01784, 1.5 * 0.01784);
        s.sizes.kind = SizeKind::Gaussian;
        s.sizes.dispersity = 0.1;
        s.box.sides = Sides::Periodic;
        DiskSet ds;
        settleAndTap(s, 14, ds);
    }
}

TEST_CASE("periodic sides: a disk thrown across the seam lands beyond it; one reaches another across it") {
    Scene s = baseScene(1);
    s.box.sides = Sides::Periodic;
    const Geometry g = geometryOf(s);
    const double d = s.d, W = g.width;
    // thrown from half a diameter before the seam at 0.05 sqrt(gL): it flies
    // about 0.05 sqrt(2 x 2.5 d) = 0.84 d before it first lands, beyond the
    // seam (had it not crossed, it would be above x = W - d / 2)
    DiskSet one({{W - 0.5 * d, 3 * d}}, d);
    one.velocity[0] = {0.05, 0.0};
    SettleStats st;
    REQUIRE_NOTHROW(st = settleUntilAtRest(one, g, s.grains, s.stopping, kChecked));
    CHECK(st.atRest);
    CHECK(one.position[0].x < 0.5 * W);
    CHECK(one.position[0].y == doctest::Approx(0.5 * d).epsilon(1e-6));
    // two disks falling side by side, a width apart but for 1.2 d across the
    // seam, the first thrown towards the seam: they collide between periodic
    // sides, never between walls
    for (Sides sides : {Sides::Periodic, Sides::Walls}) {
        Geometry box = g;
        box.sides = sides;
        DiskSet two({{W - 0.6 * d, 3 * d}, {0.6 * d, 3 * d}}, d);
        two.velocity[0] = {0.2, 0.0};
        REQUIRE_NOTHROW(st = settleUntilAtRest(two, box, s.grains, s.stopping, kChecked));
        CHECK(st.atRest);
        CAPTURE(static_cast<int>(sides));
        CHECK((st.diskCollisions > 0) == (sides == Sides::Periodic));
        CHECK(worstOverlap(two, box) < 1e-9);
    }
}

TEST_CASE("a rough floor: one disk comes to rest in a notch of the fixed row, where the geometry puts it") {
    Scene s = baseScene(1);
    s.box.roughFloor = true;
    s.box.floorD = s.d;
    s.box.floorSpacing = 1.6 * s.d;
    s.fillHeight = 0.1;
    const Geometry g = geometryOf(s);
    const double r = 0.5 * s.d, rf = g.floorRadius, spacing = g.floorDisks[1].x - g.floorDisks[0].x;
    CHECK(spacing == doctest::Approx(g.width / std::round(g.width / s.box.floorSpacing)).epsilon(1e-14));
    // resting on the two fixed disks beside it: centre above the middle of
    // them, at r_f + sqrt((r + r_f)^2 - (spacing / 2)^2)
    const double notch = rf + std::sqrt((r + rf) * (r + rf) - 0.25 * spacing * spacing);
    auto checkInNotch = [&](const DiskSet& ds) {
        const Vec2 p = ds.position[0];
        double nearest = 1e9;
        for (Vec2 f : g.floorDisks) nearest = std::min(nearest, std::fabs(f.x - p.x));
        const double offMiddle = std::fabs(nearest - 0.5 * spacing);
        CHECK(offMiddle < 0.01 * s.d);
        CHECK(p.y == doctest::Approx(notch).epsilon(1e-3));
        CHECK(worstOverlap(ds, g) < 1e-9);
    };
    DiskSet ds;
    REQUIRE(settleFromInsertion(ds, s, 21, kChecked).atRest);
    checkInNotch(ds);
    for (int tap = 0; tap < 5; ++tap) {
        REQUIRE(applyTap(ds, s, 21, tap, kChecked).atRest);
        checkInNotch(ds);
    }
}

TEST_CASE("the kick of a mixture: each disk the energy of its own mass, zero total momentum") {
    Scene s = mixtureScene(1000);
    s.box.width = 1.0;
    s.fillHeight = 1.0;
    RandomStream insertion(5, StreamPurpose::Insertion, 0), kick(5, StreamPurpose::Kick, 1);
    DiskSet ds = randomInsertion(s, 5, insertion);
    const double mean = centreOfMassHeight(ds.position);
    randomKick(ds, 0.03, mean, KickDistribution::Uniform, kick);
    Vec2 momentum{};
    double energy[2] = {0, 0}, rotation[2] = {0, 0};
    int count[2] = {0, 0};
    for (int i = 0; i < ds.size(); ++i) {
        const Body& b = ds.body[i];
        momentum += b.mass * ds.velocity[i];
        energy[ds.species[i]] += 0.5 * b.mass * norm2(ds.velocity[i]);
        rotation[ds.species[i]] += 0.5 * b.inertia * ds.spin[i] * ds.spin[i];
        ++count[ds.species[i]];
    }
    CHECK(std::fabs(momentum.x) < 1e-12);
    CHECK(std::fabs(momentum.y) < 1e-12);
    // each component uniform in [-2 v_T, 2 v_T], variance 4 v_T^2 / 3, v_T^2 = 2 <dEp> / m and
    // <dEp> = m g xi <y> of the disk's own mass: <E> = (4/3) m v_T^2 = (8/3) m g xi <y>, and the
    // spin's half of it ((2/3) I w_T^2, w_T^2 = 2 <dEp> / I)
    for (int k = 0; k < 2; ++k) {
        const double expected = 8.0 / 3.0 * bodyOf(s, s.sizes.species[k].d).mass * 0.03 * mean;
        CAPTURE(k);
        // about 500 disks of each: their mean energy has a relative spread of about 3 %
        CHECK(energy[k] / count[k] == doctest::Approx(expected).epsilon(0.1));
        CHECK(rotation[k] / count[k] == doctest::Approx(0.5 * expected).epsilon(0.1));
    }
}
