// The observables of unequal disks, periodic sides and a rough floor on exact
// cases: a square lattice of two sizes and a hexagonal lattice across the
// periodic seam, whose packing fraction, contacts, order and free volumes are
// known in closed form; pairs across the seam against a brute-force search of
// the images; the support rule on a rough floor and across the seam.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "Analysis.h"
#include "Arches.h"
#include "Contacts.h"
#include "Delaunay.h"
#include "FreeVolumes.h"
#include "Order.h"
#include "Window.h"

using namespace tapsim;

namespace {
constexpr double kPi = std::numbers::pi;

// Disks of the given radii at the given centres; nominal diameter d.
Packing disks(std::vector<Vec2> positions, const std::vector<double>& radii, double d, Geometry geometry) {
    Packing p;
    p.position = std::move(positions);
    for (double r : radii) p.body.push_back(Body::homogeneous(1.0, r));
    p.species.assign(radii.size(), 0);
    for (std::size_t i = 0; i < radii.size(); ++i) p.species[i] = radii[i] == radii[0] ? 0 : 1;
    p.geometry = std::move(geometry);
    p.d = d;
    return p;
}

Geometry box(double width, Sides sides) {
    Geometry g;
    g.width = width;
    g.sides = sides;
    return g;
}

// A checkerboard of large (radius R = 0.6 a) and small (r = 0.4 a) disks on
// the square grid of spacing a = R + r: every disk touches its four axis
// neighbours, and the diagonal neighbours (a sqrt 2 apart, 1.18 (R + R) and
// 1.77 (r + r)) are beyond every cutoff. The nominal diameter, the
// number-mean one, is a. Centres ((i + 1/2) a + shift, R + j a), wrapped into
// the period for periodic sides; disk (i, j) is large when i + j is even.
struct Checkerboard {
    double a = 0.02, R = 0.6 * a, r = 0.4 * a;
    int columns = 40, rows = 30;  // columns even: the pattern is periodic in columns a
    Packing packing(Sides sides, double shift = 0) const {
        const Geometry g = box(columns * a, sides);
        std::vector<Vec2> p;
        std::vector<double> radii;
        for (int j = 0; j < rows; ++j)
            for (int i = 0; i < columns; ++i) {
                p.push_back({g.wrap((i + 0.5) * a + shift), R + j * a});
                radii.push_back((i + j) % 2 == 0 ? R : r);
            }
        return disks(p, radii, a, g);
    }
};

// The hexagonal packing of disks of diameter d in a period of `columns` d:
// rows sqrt(3)/2 d apart, odd rows shifted by d/2, every centre shifted by
// `shift` and wrapped, so that the lattice runs across the seam.
Packing periodicHexagonal(int columns, int rows, double d, double shift) {
    const Geometry g = box(columns * d, Sides::Periodic);
    std::vector<Vec2> p;
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i)
            p.push_back({g.wrap((i + 0.5 * (j % 2)) * d + shift), 0.5 * d + j * (std::sqrt(3.0) / 2) * d});
    return disks(p, std::vector<double>(p.size(), 0.5 * d), d, g);
}

// Sum of the triangles' areas (corners by the nearest image from the first), L^2.
double totalArea(const Packing& p, const std::vector<std::array<int, 3>>& triangles) {
    double area = 0;
    for (const auto& [a, b, c] : triangles)
        area += triangleArea({0, 0}, p.geometry.separation(p.position[b], p.position[a]),
                             p.geometry.separation(p.position[c], p.position[a]));
    return area;
}

const Rect kEverything{-1e9, 1e9, -1e9, 1e9};
}  // namespace

TEST_CASE("contact bound: 6 for equal disks, more around a larger disk") {
    const Geometry g = box(1.0, Sides::Walls);
    CHECK(contactBound(disks({{0.1, 0.1}, {0.3, 0.1}}, {0.01, 0.01}, 0.02, g)) == 6);
    // 1.4 d among d: pi / asin(0.5 / (1.15 x 1.2)) = 8.47 (7 touching at d_c = 1)
    CHECK(contactBound(disks({{0.1, 0.1}, {0.3, 0.1}}, {0.7, 0.5}, 1.2, g)) == 8);

    // A disk of diameter 1.4 holding seven of diameter 1 at contact: N_c = 7 is counted.
    std::vector<Vec2> p = {{10, 10}};
    for (int k = 0; k < 7; ++k) p.push_back(Vec2{10, 10} + 1.2 * Vec2{std::cos(2 * kPi * k / 7), std::sin(2 * kPi * k / 7)});
    std::vector<double> radii(8, 0.5);
    radii[0] = 0.7;
    const Packing flower = disks(p, radii, 1.05, box(20.0, Sides::Walls));
    const auto pairs = neighbourPairs(flower, 1.02);
    const auto s = contactStatistics(flower, {9.9, 10.1, 9.9, 10.1}, pairs, 1.02);
    REQUIRE(s.fraction.size() == 9);
    CHECK(s.bulkDisks == 1);
    CHECK(s.fraction[7] == 1.0);
    CHECK(s.meanCoordination == 7.0);
}

TEST_CASE("square lattice of two sizes: rho = pi (R^2 + r^2) / (2 a^2), four contacts each, every pore "
          "2/pi - (R^2 + r^2)/a^2, between walls and across the periodic seam") {
    const Checkerboard c;
    const double a = c.a, R = c.R, r = c.r;
    const double rho = kPi * (R * R + r * r) / (2 * a * a);
    const double v = 2 / kPi - (R * R + r * r) / (a * a);  // (a^2/2 - pi (R^2 + r^2)/4) / (pi a^2 / 4)
    for (const Sides sides : {Sides::Walls, Sides::Periodic}) {
        CAPTURE(static_cast<int>(sides));
        const double shift = sides == Sides::Periodic ? 0.37 * a : 0.0;
        const Packing p = c.packing(sides, shift);
        REQUIRE_FALSE(allOfNominalDiameter(p));
        // Windows of whole periods 2a x 2a of the pattern, at any offset, across the seam too.
        for (double ox = 0; ox < 1; ox += 0.13)
            for (double oy = 0; oy < 1; oy += 0.17) {
                const Rect w{(5 + ox) * a, (5 + ox + 20) * a, (4 + oy) * a, (4 + oy + 16) * a};
                CHECK(packingFraction(p, w).rho == doctest::Approx(rho).epsilon(1e-12));
            }
        if (sides == Sides::Periodic) {
            const Rect period{0, c.columns * a, 4.3 * a, 20.3 * a};
            CHECK(packingFraction(p, period).rho == doctest::Approx(rho).epsilon(1e-12));
        }
        const Rect bulk{sides == Sides::Periodic ? 0.0 : 3 * a, c.columns * a - (sides == Sides::Periodic ? 0 : 3 * a),
                        3 * a, (c.rows - 4) * a};
        const auto pairs = neighbourPairs(p, kMaxContactCutoff);
        for (double cutoff : {1.0 + 1e-9, 1.02, 1.06, 1.15}) {
            const auto s = contactStatistics(p, bulk, pairs, cutoff);
            REQUIRE(s.fraction.size() == 9);  // pi / asin(0.4 / 1.15) = 8.8
            CHECK(s.meanCoordination == 4.0);
            CHECK(s.fraction[4] == 1.0);
        }
        // The regular triangulation cuts every cell along its large-large diagonal (the small
        // corners lie outside the orthogonal circle of the other three), so that every
        // triangle has two large corners at 45 degrees and a small one at 90.
        const auto triangles = delaunayTriangles(p);
        const int cells = (sides == Sides::Periodic ? c.columns : c.columns - 1) * (c.rows - 1);
        CHECK(triangles.size() == static_cast<std::size_t>(2 * cells));
        CHECK(std::set<std::array<int, 3>>(triangles.begin(), triangles.end()).size() == triangles.size());
        CHECK(totalArea(p, triangles) == doctest::Approx(cells * a * a).epsilon(1e-12));
        const auto all = bulkFreeVolumes(p, kEverything, triangles);
        REQUIRE(all.v.size() == triangles.size());
        for (double x : all.v) REQUIRE(x == doctest::Approx(v).epsilon(1e-12));
        CHECK(all.area == doctest::Approx(cells * a * a).epsilon(1e-12));
    }
}

TEST_CASE("hexagonal lattice across the periodic seam: rho = pi/(2 sqrt 3), six contacts, psi6 = 1 for every "
          "disk, every triangle sqrt(3)/pi - 1/2 and counted once") {
    const double d = 0.02;
    const int columns = 30, rows = 24;
    const Packing p = periodicHexagonal(columns, rows, d, 0.3 * d);
    REQUIRE(std::count_if(p.position.begin(), p.position.end(), [&](Vec2 q) { return q.x < 0.5 * d; }) > 0);
    const double cellHeight = std::sqrt(3.0) * d;  // two rows
    for (double oy = 0; oy < 1; oy += 0.17) {
        const Rect strip{0, columns * d, (3 + oy) * d, (3 + oy) * d + 8 * cellHeight};
        CHECK(packingFraction(p, strip).rho == doctest::Approx(kPi / (2 * std::sqrt(3.0))).epsilon(1e-12));
    }

    const AnalysisSettings settings = readAnalysisSettings(nlohmann::json::object(), "test");
    const PackingAnalysis a = analysePacking(p, settings, 0.4);
    CHECK(a.window.rect.xLo == 0.0);  // the full period, no wall margins
    CHECK(a.window.rect.xHi == columns * d);
    for (const auto& c : a.contacts) {
        CHECK(c.bulkDisks > 300);
        CHECK(c.fraction.size() == 7);
        CHECK(c.meanCoordination == 6.0);
        CHECK(c.fraction[6] == 1.0);
    }
    CHECK(a.order->regions[1].disks == 0);  // no walls
    CHECK(a.arches->arches.empty());
    CHECK(a.arches->unsupported == 0);  // no disk needs a wall
    // psi6 = 1 for every disk, the bottom and top rows too, and one orientation across the seam.
    const auto psi = sixfoldOrder(p, neighbourPairs(p, 1.2), 1.2);
    for (const auto& z : psi) REQUIRE(std::abs(z - std::complex<double>(1.0, 0.0)) < 1e-12);

    // Each row pair holds `columns` upward and `columns` downward triangles, the seam's among them.
    const auto triangles = delaunayTriangles(p);
    CHECK(triangles.size() == static_cast<std::size_t>(2 * columns * (rows - 1)));
    CHECK(std::set<std::array<int, 3>>(triangles.begin(), triangles.end()).size() == triangles.size());
    CHECK(totalArea(p, triangles) == doctest::Approx(columns * d * (rows - 1) * std::sqrt(3.0) / 2 * d).epsilon(1e-12));
    const auto all = bulkFreeVolumes(p, kEverything, triangles);
    for (double x : all.v) REQUIRE(x == doctest::Approx(std::sqrt(3.0) / kPi - 0.5).epsilon(1e-12));
    int acrossSeam = 0;
    for (const auto& [i, j, k] : triangles)
        acrossSeam += std::abs(p.position[i].x - p.position[j].x) > 0.5 * columns * d ||
                      std::abs(p.position[i].x - p.position[k].x) > 0.5 * columns * d;
    CHECK(acrossSeam == 2 * (rows - 1));  // one upward and one downward per row pair
    const auto& pores = a.pores.value();
    CHECK(pores.histogram.count[10] == pores.bulkTriangles);
}

TEST_CASE("periodic pairs equal a brute-force search over the images, also in a period narrower than two reaches") {
    for (const double width : {0.6, 0.05}) {
        CAPTURE(width);
        std::vector<Vec2> p;
        std::vector<double> radii;
        for (int k = 0; k < 300; ++k) {
            // a deterministic scatter over the period, a third of the disks near the seam
            const double u = std::fmod(0.618034 * k, 1.0), v = std::fmod(0.414214 * k, 1.0);
            p.push_back({k % 3 == 0 ? std::fmod(width - 0.02 + 0.04 * u, width) : u * width, 0.3 * v});
            radii.push_back(k % 2 == 0 ? 0.007 : 0.01);
        }
        const Packing packing = disks(p, radii, 0.017, box(width, Sides::Periodic));
        const double reach = 1.3;
        const auto pairs = neighbourPairs(packing, reach);
        std::vector<NeighbourPair> brute;
        for (int i = 0; i < packing.size(); ++i)
            for (int j = i + 1; j < packing.size(); ++j) {
                Vec2 best = p[j] - p[i];
                for (double image : {-width, width}) {
                    const Vec2 s = p[j] + Vec2{image, 0} - p[i];
                    if (norm(s) < norm(best)) best = s;
                }
                if (norm(best) < reach * (radii[i] + radii[j])) brute.push_back({i, j, norm(best), best});
            }
        REQUIRE(brute.size() > 100);
        REQUIRE(pairs.size() == brute.size());
        int acrossSeam = 0;
        for (std::size_t k = 0; k < pairs.size(); ++k) {
            CHECK(pairs[k].i == brute[k].i);
            CHECK(pairs[k].j == brute[k].j);
            CHECK(pairs[k].distance == doctest::Approx(brute[k].distance).epsilon(1e-12));
            CHECK(pairs[k].bond.x == doctest::Approx(brute[k].bond.x).epsilon(1e-12));
            acrossSeam += std::abs(p[pairs[k].j].x - p[pairs[k].i].x) > 0.5 * width;
        }
        CHECK(acrossSeam > 10);
    }
}

TEST_CASE("a rough floor supports like the floor; arches and their supports across the periodic seam") {
    const double d = 0.1, mu = 0.4;
    const ArchRule rule{1.02, mu};
    const auto arches = [&](const Packing& p) { return findArches(p, neighbourPairs(p, rule.contactCutoff), rule); };
    // A rough floor of touching disks of diameter d on the plane floor.
    Geometry rough = box(2.0, Sides::Walls);
    rough.floorRadius = 0.5 * d;
    for (int k = 0; k < 20; ++k) rough.floorDisks.push_back({(k + 0.5) * d, 0.5 * d});
    CHECK(rough.floorTop() == d);
    // A disk in the hollow between two floor disks rests on both: supported by the floor.
    const Vec2 hollow{5 * d, 0.5 * d + std::sqrt(3.0) / 2 * d};
    const auto held = arches(disks({hollow}, {0.5 * d}, d, rough));
    CHECK(held.supports[0].left == kFloor);
    CHECK(held.supports[0].right == kFloor);
    CHECK(held.unsupported == 0);
    // On a flat floor the same disk floats; lifted 3 % of d off the floor disks it floats too.
    CHECK(arches(disks({hollow}, {0.5 * d}, d, box(2.0, Sides::Walls))).unsupported == 1);
    CHECK(arches(disks({hollow + Vec2{0, 0.03 * d}}, {0.5 * d}, d, rough)).unsupported == 1);
    // The window's floor margin is measured above the rough floor's top.
    CHECK(bulkWindow(disks({hollow}, {0.5 * d}, d, rough), WindowRule{}).rect.yLo == doctest::Approx(d + 3 * d));

    // Two disks leaning on each other over the gap between two floor disks 2.41 d apart (each
    // rests on one at 45 degrees) form an arch of two, with the floor on either side.
    Geometry sparse = box(2.0, Sides::Walls);
    sparse.floorRadius = 0.5 * d;
    const double spacing = (1 + std::sqrt(2.0)) * d;
    for (int k = 0; k < 6; ++k) sparse.floorDisks.push_back({0.2 + k * spacing, 0.5 * d});
    const Vec2 A = sparse.floorDisks[2] + d * Vec2{std::sqrt(0.5), std::sqrt(0.5)}, B = A + Vec2{d, 0};
    const auto pair = arches(disks({A, B}, {0.5 * d, 0.5 * d}, d, sparse));
    REQUIRE(pair.arches.size() == 1);
    CHECK(pair.arches[0] == std::vector<int>{0, 1});
    CHECK(pair.supports[0].left == kFloor);
    CHECK(pair.supports[0].right == 1);
    CHECK(pair.supports[1].left == 0);
    CHECK(pair.supports[1].right == kFloor);

    // The same arch across the seam of a periodic box, and of disks of unequal size
    // (each contact within 1.02 of the pair's own sum of radii).
    Geometry seam = box(2.0, Sides::Periodic);
    seam.floorRadius = 0.5 * d;
    const double shift = 2.0 - A.x - 0.3 * d;  // A just left of the seam, B across it
    for (const Vec2 f : sparse.floorDisks) seam.floorDisks.push_back({seam.wrap(f.x + shift), f.y});
    const Vec2 As{seam.wrap(A.x + shift), A.y}, Bs{seam.wrap(B.x + shift), B.y};
    REQUIRE(Bs.x < As.x);
    const auto across = arches(disks({As, Bs}, {0.5 * d, 0.5 * d}, d, seam));
    REQUIRE(across.arches.size() == 1);
    CHECK(across.supports[0].right == 1);
    CHECK(across.supports[1].left == 0);
    CHECK(across.supports[0].left == kFloor);
    CHECK(across.supports[1].right == kFloor);
    // A smaller B touching A at the same angle: still an arch (its floor disk moved to touch it).
    Geometry small = sparse;
    const Vec2 Bsmall = A + Vec2{0.5 * d + 0.35 * d, 0};
    small.floorDisks[3] = Bsmall + (0.35 * d + 0.5 * d) * Vec2{std::sqrt(0.5), -std::sqrt(0.5)};
    const auto unequal = arches(disks({A, Bsmall}, {0.5 * d, 0.35 * d}, d, small));
    REQUIRE(unequal.arches.size() == 1);
    CHECK(unequal.supports[1].right == kFloor);

    // Between periodic sides there is no wall: a disk at x = r leaning on a disk on the floor
    // is held by a wall between walls and by nothing across the seam.
    const Vec2 F{0.5 * d + 0.8 * d, 0.5 * d}, W{0.5 * d, F.y + 0.6 * d};
    CHECK(arches(disks({F, W}, {0.5 * d, 0.5 * d}, d, box(2.0, Sides::Walls))).supports[1].left == kLeftWall);
    CHECK_FALSE(arches(disks({F, W}, {0.5 * d, 0.5 * d}, d, box(2.0, Sides::Periodic))).supports[1].supported());
}
