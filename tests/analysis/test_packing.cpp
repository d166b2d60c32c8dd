// Integration tests on a real settled packing (1000 disks, settled from
// insertion and given the zero tap at xi = 3 %): the totals of every
// observable add up and agree with independent counts on a fine grid; the
// mobility of Eq. 10 equals the centre-of-mass form.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "Analysis.h"
#include "AnalysisStore.h"
#include "Delaunay.h"
#include "Mobility.h"
#include "SettledPacking.h"

using namespace tapsim;

namespace {
const Scene& kScene = standardScene();

// Area of the convex hull (Andrew's monotone chain), L^2.
double convexHullArea(std::vector<Vec2> p) {
    std::sort(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    std::vector<Vec2> h(2 * p.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
        h[k++] = p[i];
    }
    for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
        while (k >= t && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
        h[k++] = p[i];
    }
    double area = 0;
    for (std::size_t i = 0; i + 1 < k; ++i) area += 0.5 * cross(h[i], h[i + 1]);
    return area;
}

// A grid of points of spacing `step` over the box [0, width] x [0, height].
struct Grid {
    double step;
    int nx, ny;
    std::vector<char> mark;
    Grid(double width, double height, double s)
        : step(s), nx(static_cast<int>(width / s)), ny(static_cast<int>(height / s)), mark(nx * ny, 0) {}
    Vec2 point(int i, int j) const { return {(i + 0.5) * step, (j + 0.5) * step}; }
    // Calls f(index, point) for the grid points in the box [lo, hi].
    template <typename F>
    void forEachIn(Vec2 lo, Vec2 hi, F f) {
        const int i0 = std::max(0, static_cast<int>(lo.x / step) - 1), i1 = std::min(nx - 1, static_cast<int>(hi.x / step) + 1);
        const int j0 = std::max(0, static_cast<int>(lo.y / step) - 1), j1 = std::min(ny - 1, static_cast<int>(hi.y / step) + 1);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) f(j * nx + i, point(i, j));
    }
};
}  // namespace

TEST_CASE("real settled packing: connectivity fractions sum to 1 and average to <N_c>") {
    const auto a = analysePacking(settledPacking(), readAnalysisSettings(nlohmann::json::object(), "defaults"),
                                  kScene.grains.mu);
    std::printf("settled packing: rho = %.4f in [%.3f, %.3f] x [%.3f, %.3f] L, free surface %.2f d, %d disks\n",
                a.rho->rho, a.window.rect.xLo, a.window.rect.xHi, a.window.rect.yLo, a.window.rect.yHi,
                a.window.surfaceHeight / kScene.d, a.rho->disksInWindow);
    CHECK(a.rho->rho > 0.7);   // a random 2D disk packing: between random loose and hexagonal
    CHECK(a.rho->rho < 0.9069);
    double previous = 0;
    for (const auto& c : a.contacts) {
        double sum = 0, mean = 0;
        for (int q = 0; q <= 6; ++q) {
            sum += c.fraction[q];
            mean += q * c.fraction[q];
        }
        std::printf("  d_c = %.2f d: <N_c> = %.3f\n", c.cutoff, c.meanCoordination);
        CHECK(sum == doctest::Approx(1.0).epsilon(1e-14));
        CHECK(mean == doctest::Approx(c.meanCoordination).epsilon(1e-14));
        CHECK(c.bulkDisks == a.rho->disksInWindow);
        CHECK(c.meanCoordination >= previous);  // a larger cutoff never loses a contact
        previous = c.meanCoordination;
    }
}

TEST_CASE("real settled packing: the triangles tile the hull; bulk pores plus disk sectors fill the bulk triangles") {
    const auto& p = settledPacking().position;
    const double d = kScene.d;
    const auto triangles = delaunayTriangles(settledPacking());
    double all = 0;
    for (const auto& [i, j, k] : triangles) {
        const double t = triangleArea(p[i], p[j], p[k]);
        REQUIRE(t > 0);  // counter-clockwise, none degenerate inside the hull
        all += t;
    }
    CHECK(all == doctest::Approx(convexHullArea(p)).epsilon(1e-12));

    const auto a = analysePacking(settledPacking(), readAnalysisSettings(nlohmann::json::object(), "defaults"),
                                  kScene.grains.mu);
    const auto& pores = a.pores.value();
    // Independent count on a grid of spacing d/40: points inside some bulk
    // triangle (the triangulated bulk area), and those of them inside no disk
    // (the pore area).
    Grid g(kScene.box.width, a.window.surfaceHeight, d / 40);
    const Rect& w = a.window.rect;
    int bulk = 0;
    for (const auto& [i, j, k] : triangles) {
        if (!w.contains(p[i]) || !w.contains(p[j]) || !w.contains(p[k])) continue;
        ++bulk;
        const Vec2 lo{std::min({p[i].x, p[j].x, p[k].x}), std::min({p[i].y, p[j].y, p[k].y})};
        const Vec2 hi{std::max({p[i].x, p[j].x, p[k].x}), std::max({p[i].y, p[j].y, p[k].y})};
        g.forEachIn(lo, hi, [&](int n, Vec2 q) {
            if (cross(p[j] - p[i], q - p[i]) >= 0 && cross(p[k] - p[j], q - p[j]) >= 0 &&
                cross(p[i] - p[k], q - p[k]) >= 0)
                g.mark[n] = 1;
        });
    }
    CHECK(bulk == pores.bulkTriangles);
    const double cell = g.step * g.step;
    const double union_ = cell * static_cast<double>(std::count(g.mark.begin(), g.mark.end(), 1));
    for (const Vec2 c : p)
        g.forEachIn(c - Vec2{d / 2, d / 2}, c + Vec2{d / 2, d / 2}, [&](int n, Vec2 q) {
            if (g.mark[n] && norm2(q - c) <= d * d / 4) g.mark[n] = 2;
        });
    const double pore = cell * static_cast<double>(std::count(g.mark.begin(), g.mark.end(), 1));
    const double diskArea = std::numbers::pi * d * d / 4;
    std::printf("bulk triangles %d: area %.6f L^2 (grid %.6f), pores %.6f L^2 (grid %.6f), disks %.6f L^2, v0_pore %.4f +- %.4f\n",
                pores.bulkTriangles, pores.bulkArea, union_, pores.poreArea, pore,
                pores.bulkTriangles * diskArea / 2, pores.tail.v0.value_or(NAN), pores.tail.error.value_or(NAN));
    CHECK(pores.bulkArea == doctest::Approx(union_).epsilon(2e-3));
    CHECK(pores.poreArea == doctest::Approx(pore).epsilon(1e-2));
    CHECK(pores.bulkArea == doctest::Approx(pores.poreArea + pores.bulkTriangles * diskArea / 2).epsilon(1e-12));
    int histogram = pores.histogram.below + pores.histogram.above;
    for (int c : pores.histogram.count) histogram += c;
    CHECK(histogram == pores.bulkTriangles);
    REQUIRE(pores.tail.v0.has_value());
}

TEST_CASE("real settled packing: rho agrees with the covered share of the window on a grid") {
    const auto& p = settledPacking().position;
    const double d = kScene.d;
    const auto a = analysePacking(settledPacking(), readAnalysisSettings(nlohmann::json::object(), "defaults"),
                                  kScene.grains.mu);
    const Rect& w = a.window.rect;
    Grid g(kScene.box.width, a.window.surfaceHeight, d / 40);
    for (const Vec2 c : p)
        g.forEachIn(c - Vec2{d / 2, d / 2}, c + Vec2{d / 2, d / 2}, [&](int n, Vec2 q) {
            if (norm2(q - c) <= d * d / 4) g.mark[n] = 1;
        });
    int inside = 0, covered = 0;
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
            const Vec2 q = g.point(i, j);
            if (q.x < w.xLo || q.x > w.xHi || q.y < w.yLo || q.y > w.yHi) continue;
            ++inside;
            covered += g.mark[j * g.nx + i];
        }
    CHECK(a.rho->rho == doctest::Approx(static_cast<double>(covered) / inside).epsilon(2e-3));
}

TEST_CASE("real settled packing: every arch member is supported and mutually stable with another member") {
    const auto a = analysePacking(settledPacking(), readAnalysisSettings(nlohmann::json::object(), "defaults"),
                                  kScene.grains.mu);
    const auto& arches = a.arches.value();
    int members = 0;
    for (std::size_t k = 0; k < arches.arches.size(); ++k) {
        const auto& arch = arches.arches[k];
        REQUIRE(arch.size() >= 2);
        members += static_cast<int>(arch.size());
        for (int i : arch) {
            CHECK(arches.archOf[i] == static_cast<int>(k));
            const Supports& s = arches.supports[i];
            REQUIRE(s.supported());
            const bool mutual = (s.left >= 0 && arches.supports[s.left].has(i) && arches.archOf[s.left] == int(k)) ||
                                (s.right >= 0 && arches.supports[s.right].has(i) && arches.archOf[s.right] == int(k));
            CHECK(mutual);
        }
    }
    CHECK(members == static_cast<int>(std::count_if(arches.archOf.begin(), arches.archOf.end(), [](int k) { return k >= 0; })));
    std::printf("arches: %zu, %d disks in arches, %d disks unsupported\n", arches.arches.size(), members,
                arches.unsupported);
    CHECK(!arches.arches.empty());
}

TEST_CASE("mobility: a packing shifted down by a known amount, and Eq. 10 disk by disk") {
    const auto& p = settledPacking().position;
    const double d = kScene.d, shift = 0.037 * d;
    std::vector<Vec2> down = p;
    for (auto& q : down) q.y -= shift;
    const auto rows = mobilitySeries({{0, centreOfMassHeight(p)}, {1, centreOfMassHeight(down)}, {3, 0.0}}, d);
    REQUIRE(rows.size() == 1);  // tap 1 has no tap 2: no mobility there
    CHECK(rows[0].tap == 0);
    CHECK(rows[0].mobility == doctest::Approx(0.037).epsilon(1e-9));
    // Eq. 10 with a different displacement for every disk.
    std::vector<Vec2> moved = p;
    double sum = 0;
    for (std::size_t i = 0; i < moved.size(); ++i) {
        moved[i].y -= 0.01 * d * std::sin(static_cast<double>(i));
        sum += -(moved[i].y - p[i].y) / d;
    }
    CHECK(mobility(centreOfMassHeight(p), centreOfMassHeight(moved), d) ==
          doctest::Approx(sum / static_cast<double>(p.size())).epsilon(1e-9));
}
