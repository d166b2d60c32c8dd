// Geometry of the observables on exact cases: the disk area inside a
// rectangle against numeric integration, and the perfect hexagonal and
// square packings, whose packing fraction, coordination and Delaunay free
// volumes are known in closed form.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "Analysis.h"
#include "Contacts.h"
#include "Delaunay.h"
#include "FreeVolumes.h"
#include "Lattices.h"
#include "Order.h"
#include "Window.h"

using namespace tapsim;
using test::Lattice;

namespace {
constexpr double kPi = std::numbers::pi;

// Disk area in the rectangle by the midpoint rule in the angle theta of
// x = c.x + r sin(theta), over the thetas whose x lies in [xLo, xHi]:
// dx = r cos(theta) dtheta turns the square-root end points of the chord
// length into a smooth integrand (with kinks only where a chord starts to be
// clipped by a horizontal edge).
double numericDiskRectangleArea(Vec2 c, double r, const Rect& w, int steps = 100000) {
    const double lo = std::asin(std::clamp((w.xLo - c.x) / r, -1.0, 1.0));
    const double hi = std::asin(std::clamp((w.xHi - c.x) / r, -1.0, 1.0));
    double sum = 0;
    for (int k = 0; k < steps; ++k) {
        const double theta = lo + (k + 0.5) * (hi - lo) / steps;
        const double h = r * std::cos(theta);
        const double len = std::min(w.yHi, c.y + h) - std::max(w.yLo, c.y - h);
        if (len > 0) sum += len * h;  // h = r cos(theta)
    }
    return sum * (hi - lo) / steps;
}

AnalysisSettings allObservables() {
    AnalysisSettings s = readAnalysisSettings(nlohmann::json::object(), "test");
    return s;
}
}  // namespace

TEST_CASE("disk area inside a rectangle equals numeric integration at every position across edges and corners") {
    const double r = 0.05;
    // A wide window and a strip narrower than the disk (cut on both sides at once).
    for (const Rect w : {Rect{0.3, 0.7, 0.2, 0.5}, Rect{0.3, 0.3 + 0.6 * r, 0.0, 1.0}, Rect{0.3, 0.33, 0.4, 0.43}}) {
        double worst = 0;
        int cut = 0;
        for (double x = w.xLo - 1.2 * r; x <= w.xHi + 1.2 * r; x += r / 7)
            for (double y = w.yLo - 1.2 * r; y <= w.yLo + 1.2 * r; y += r / 7) {
                for (const Vec2 c : {Vec2{x, y}, Vec2{x, w.yHi - (y - w.yLo)}}) {
                    const double exact = diskRectangleArea(c, r, w);
                    const double numeric = numericDiskRectangleArea(c, r, w);
                    worst = std::max(worst, std::abs(exact - numeric) / (kPi * r * r));
                    cut += exact > 0 && exact < kPi * r * r * (1 - 1e-9);
                    REQUIRE(exact >= 0);
                    REQUIRE(exact <= kPi * r * r * (1 + 1e-15));
                }
            }
        CHECK(cut > 100);  // the scan really crosses the edges and corners
        CHECK(worst < 1e-8);
    }
    // Exact special cases: wholly inside, half, quarter (centre on a corner), outside, tangent.
    const Rect w{0, 1, 0, 1};
    CHECK(diskRectangleArea({0.5, 0.5}, r, w) == doctest::Approx(kPi * r * r).epsilon(1e-15));
    CHECK(diskRectangleArea({0.5, 0.0}, r, w) == doctest::Approx(kPi * r * r / 2).epsilon(1e-14));
    CHECK(diskRectangleArea({1.0, 1.0}, r, w) == doctest::Approx(kPi * r * r / 4).epsilon(1e-14));
    CHECK(diskRectangleArea({1.0 + r, 0.5}, r, w) == 0.0);
    CHECK(diskRectangleArea({2.0, 2.0}, r, w) == 0.0);
    // Tangent to an edge from inside and outside, off by an ulp or so: the
    // area is well conditioned there (the true cap is of order r^2 1e-24).
    for (double dx : {-1e-16, 0.0, 1e-16}) {
        CHECK(std::abs(diskRectangleArea({r + dx, 0.5}, r, w) / (kPi * r * r) - 1) < 1e-14);
        CHECK(std::abs(diskRectangleArea({-r + dx, 0.5}, r, w)) < 1e-14 * r * r);
        CHECK(std::abs(diskRectangleArea({0.5, 1 + r + dx}, r, w)) < 1e-14 * r * r);
    }
}

TEST_CASE("hexagonal packing: rho = pi/(2 sqrt 3) in every window of whole lattice cells, coordination 6, "
          "every bulk pore sqrt(3)/pi - 1/2") {
    const double d = 0.02;
    const Lattice l = test::hexagonalLattice(40, 30, d);
    const double cellHeight = std::sqrt(3.0) * d;  // two rows: the lattice's rectangular period is d x sqrt(3) d
    for (double ox = 0; ox < 1; ox += 0.13)
        for (double oy = 0; oy < 1; oy += 0.17) {
            const Rect w{(5 + ox) * d, (5 + ox + 20) * d, (4 + oy) * d, (4 + oy) * d + 8 * cellHeight};
            const auto f = packingFraction(l.packing(), w);
            CHECK(f.rho == doctest::Approx(kPi / (2 * std::sqrt(3.0))).epsilon(1e-12));
        }

    const AnalysisSettings settings = allObservables();
    const PackingAnalysis a = analysePacking(l.packing(), settings, 0.4);
    CHECK(a.window.surfaceHeight == doctest::Approx(l.topCentre + 0.5 * d).epsilon(1e-15));
    CHECK(a.window.rect.xLo == doctest::Approx(3 * d));
    CHECK(a.window.rect.yHi == doctest::Approx(l.topCentre + 0.5 * d - 4 * d));
    REQUIRE(a.contacts.size() == 3);
    for (const auto& c : a.contacts) {
        CHECK(c.bulkDisks > 300);
        CHECK(c.meanCoordination == 6.0);
        CHECK(c.fraction[6] == 1.0);
    }
    const auto triangles = delaunayTriangles(l.packing());
    const auto v = bulkFreeVolumes(l.packing(), a.window.rect, triangles).v;
    REQUIRE(v.size() > 500);
    for (double x : v) REQUIRE(x == doctest::Approx(std::sqrt(3.0) / kPi - 0.5).epsilon(1e-10));
    const auto& p = a.pores.value();
    CHECK(p.bulkTriangles == static_cast<int>(v.size()));
    CHECK(p.histogram.count[10] == p.bulkTriangles);  // 0.0513 lies in [0.050, 0.055)
    CHECK(p.tail.count == 0);
    CHECK_FALSE(p.tail.v0.has_value());
    // A triangulated lattice: 2 (N - 1) - hull vertices finite triangles.
    CHECK(p.triangles == static_cast<int>(triangles.size()));
    CHECK(a.arches.value().arches.empty());  // each disk rests on the two below it
    CHECK(a.arches.value().unsupported == 0);
    // Six-fold order: every bond at a multiple of 60 degrees, in every region (the bottom row and
    // the disks at the walls too, with fewer neighbours), all of one orientation.
    int counted = 0;
    for (const RegionOrder& r : a.order.value().regions) {
        CHECK(r.disks > 0);
        counted += r.disks;
        CHECK(r.meanPsi6 == doctest::Approx(1.0).epsilon(1e-12));
        CHECK(r.orderedFraction == 1.0);
        CHECK(r.globalPsi6 == doctest::Approx(1.0).epsilon(1e-12));
    }
    CHECK(a.order.value().regions[2].disks == a.contacts[0].bulkDisks);  // bulk: the window's disks
    // Everything below the window's top is in some region; the surface layer above it in none.
    const auto below = std::count_if(l.positions.begin(), l.positions.end(),
                                     [&](Vec2 q) { return q.y < a.window.rect.yHi; });
    CHECK(counted == below);
    CHECK(counted < static_cast<int>(l.positions.size()));
}

TEST_CASE("six-fold order does not depend on the lattice's orientation; a lone disk has none") {
    const double d = 0.02;
    const Lattice l = test::hexagonalLattice(12, 10, d);
    for (double angle : {0.1, 0.5, 1.0}) {
        std::vector<Vec2> turned;
        for (Vec2 p : l.positions)
            turned.push_back({std::cos(angle) * p.x - std::sin(angle) * p.y, std::sin(angle) * p.x + std::cos(angle) * p.y});
        turned.push_back({10.0, 10.0});  // far from all
        const Packing packing = test::equalDisks(turned, d, 100.0);
        const auto psi = sixfoldOrder(packing, neighbourPairs(packing, 1.2), 1.2);
        for (std::size_t k = 0; k + 1 < turned.size(); ++k) {
            REQUIRE(std::abs(psi[k]) == doctest::Approx(1.0).epsilon(1e-12));
            // The phase turns by 6 angle: the same for every disk.
            REQUIRE(std::abs(psi[k] - std::polar(1.0, 6 * angle)) < 1e-12);
        }
        CHECK(psi.back() == std::complex<double>(0.0, 0.0));
    }
}

TEST_CASE("square packing (co-circular Delaunay): coordination 4, every bulk pore 2/pi - 1/2") {
    const double d = 0.02;
    const Lattice l = test::squareLattice(40, 30, d);
    const AnalysisSettings settings = allObservables();
    const PackingAnalysis a = analysePacking(l.packing(), settings, 0.4);
    CHECK(a.window.surfaceHeight == doctest::Approx(l.topCentre + 0.5 * d).epsilon(1e-15));
    for (const auto& c : a.contacts) {
        CHECK(c.meanCoordination == 4.0);
        CHECK(c.fraction[4] == 1.0);
    }
    const Rect whole{5 * d, 25 * d, 4 * d, 24 * d};  // 20 x 20 cells
    CHECK(packingFraction(l.packing(), whole).rho == doctest::Approx(kPi / 4).epsilon(1e-12));
    const auto v = bulkFreeVolumes(l.packing(), a.window.rect, delaunayTriangles(l.packing())).v;
    REQUIRE(v.size() > 500);
    for (double x : v) REQUIRE(x == doctest::Approx(2 / kPi - 0.5).epsilon(1e-10));
    CHECK(a.pores.value().histogram.count[27] == static_cast<int>(v.size()));  // 0.1366 in [0.135, 0.140)
    // Each square cell is split into two triangles, whichever diagonal CGAL takes.
    const int cells = 39 * 29;
    CHECK(a.pores.value().triangles == 2 * cells);
    CHECK(a.arches.value().arches.empty());
    // Six-fold order: the four bonds of a square cancel, exp(6 i k pi/2) = (-1)^k; a disk at a
    // wall or on the floor keeps three (|psi6| = 1/3), a corner disk two that cancel.
    const auto& bulk = a.order.value().regions[2];
    CHECK(bulk.disks == a.contacts[0].bulkDisks);
    CHECK(bulk.meanPsi6 < 1e-12);
    CHECK(bulk.orderedFraction == 0.0);
    const auto& floor = a.order.value().regions[0];  // rows 0, 1, 2: 40 edge disks of 120 at 1/3 (2 corners at 0)
    CHECK(floor.disks == 120);
    CHECK(floor.meanPsi6 == doctest::Approx((38 + 4) / 3.0 / 120).epsilon(1e-12));
}

TEST_CASE("neighbour pairs from the sweep equal the brute-force list") {
    const Lattice l = test::hexagonalLattice(12, 9, 0.05);
    std::vector<Vec2> p = l.positions;
    for (std::size_t i = 0; i < p.size(); ++i) p[i].y += 0.004 * std::sin(1.7 * static_cast<double>(i));  // break ties
    const auto pairs = neighbourPairs(test::equalDisks(p, 0.05, l.width), 1.3);
    std::vector<NeighbourPair> brute;
    for (int i = 0; i < static_cast<int>(p.size()); ++i)
        for (int j = i + 1; j < static_cast<int>(p.size()); ++j)
            if (norm(p[j] - p[i]) < 1.3 * 0.05) brute.push_back({i, j, norm(p[j] - p[i]), p[j] - p[i]});
    REQUIRE(pairs.size() == brute.size());
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        CHECK(pairs[k].i == brute[k].i);
        CHECK(pairs[k].j == brute[k].j);
        CHECK(pairs[k].distance == doctest::Approx(brute[k].distance).epsilon(1e-15));
    }
}

TEST_CASE("exponential tail: the maximum-likelihood v0 recovers the scale of exponential quantiles") {
    std::vector<double> v;
    const double v0 = 0.07, from = 0.25;
    const int n = 4000;
    for (int k = 0; k < n; ++k) v.push_back(from - v0 * std::log(1 - (k + 0.5) / n));
    for (int k = 0; k < 500; ++k) v.push_back(0.1);  // below the tail: ignored
    const auto t = exponentialTail(v, from, 20);
    CHECK(t.count == n);
    CHECK(*t.v0 == doctest::Approx(v0).epsilon(2e-3));
    CHECK(*t.error == doctest::Approx(v0 / std::sqrt(n)).epsilon(2e-3));
    CHECK_FALSE(exponentialTail(v, 10.0, 20).v0.has_value());
}

TEST_CASE("exponential tail of pooled bins: each bin at its centre, the bins below the tail left out") {
    // 10 values in [0.25, 0.255) and 30 in [0.30, 0.305), from = 0.25: the
    // excesses at the bin centres are 0.0025 and 0.0525, so
    // v0 = (10 x 0.0025 + 30 x 0.0525) / 40 = 0.04, error 0.04 / sqrt(40).
    std::vector<long long> count(kFreeVolumeBins, 0);
    count[10] = 1000;  // v in [0.05, 0.055): below the tail
    count[50] = 10;
    count[60] = 30;
    const auto t = exponentialTailOfBins(count, 0.25, 20);
    CHECK(t.count == 40);
    CHECK(*t.v0 == doctest::Approx(0.04).epsilon(1e-12));
    CHECK(*t.error == doctest::Approx(0.04 / std::sqrt(40.0)).epsilon(1e-12));
    CHECK_FALSE(exponentialTailOfBins(count, 0.25, 41).v0.has_value());  // fewer than minCount
    // a tail_from inside a bin: that bin is not wholly in the tail
    CHECK(exponentialTailOfBins(count, 0.2525, 20).count == 30);
}

TEST_CASE("free-volume histogram: fixed bins, out-of-range values counted apart") {
    FreeVolumeHistogram h;
    for (double v : {-0.01, 0.0, 0.0049, 0.005, 0.1366, 1.999, 2.0, 5.0}) h.add(v);
    CHECK(h.below == 1);
    CHECK(h.above == 2);
    CHECK(h.count[0] == 2);
    CHECK(h.count[1] == 1);
    CHECK(h.count[27] == 1);
    CHECK(h.count[399] == 1);
}
