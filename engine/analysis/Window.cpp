#include "Window.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace tapsim {

namespace {
// sqrt(r^2 - s^2) as sqrt((r - s)(r + s)): accurate near |s| = r (tangency).
double halfChord(double s, double r) { return std::sqrt(std::max(0.0, (r - s) * (r + s))); }

// Integral of sqrt(r^2 - u^2) from 0 to s, for |s| <= r. asin(s/r) is taken
// as atan2(s, halfChord): near |s| = r, asin of a rounded s/r would lose half
// the digits, and the two terms cancel there.
double chordIntegral(double s, double r) {
    const double h = halfChord(s, r);
    return 0.5 * (s * h + r * r * std::atan2(s, h));
}
}  // namespace

double diskRectangleArea(Vec2 c, double r, const Rect& w) {
    const double uLo = std::max(w.xLo - c.x, -r), uHi = std::min(w.xHi - c.x, r);
    const double a = w.yLo - c.y, b = w.yHi - c.y;  // the horizontal edges, relative to the centre
    if (uLo >= uHi || a >= r || b <= -r || a >= b) return 0.0;  // no overlap
    if (uLo == -r && uHi == r && a <= -r && b >= r) return std::numbers::pi * r * r;  // wholly inside
    std::array<double, 6> cuts{uLo, uHi};
    std::size_t n = 2;
    for (double t : {a, b}) {
        if (std::abs(t) >= r) continue;  // this edge misses the circle
        const double s = halfChord(t, r);
        for (double u : {-s, s})
            if (u > uLo && u < uHi) cuts[n++] = u;
    }
    for (std::size_t k = 1; k < n; ++k)  // insertion sort of at most six cuts
        for (std::size_t m = k; m > 0 && cuts[m] < cuts[m - 1]; --m) std::swap(cuts[m], cuts[m - 1]);
    double area = 0.0;
    for (std::size_t k = 0; k + 1 < n; ++k) {
        const double p = cuts[k], q = cuts[k + 1];
        if (q <= p) continue;
        const double m = 0.5 * (p + q), h = halfChord(m, r);
        const bool topIsEdge = b < h, bottomIsEdge = a > -h;
        if ((topIsEdge ? b : h) <= (bottomIsEdge ? a : -h)) continue;  // the chord misses [a, b] here
        const double ofH = chordIntegral(q, r) - chordIntegral(p, r);
        area += (topIsEdge ? b * (q - p) : ofH) - (bottomIsEdge ? a * (q - p) : -ofH);
    }
    return area;
}

double freeSurfaceHeight(const Packing& packing, double columnWidth) {
    const double width = packing.geometry.width;
    const int columns = std::max(1, static_cast<int>(std::floor(width / columnWidth)));
    std::vector<double> top(columns, packing.geometry.floorTop());
    for (int i = 0; i < packing.size(); ++i) {
        const Vec2 p = packing.position[i];
        const int k = std::clamp(static_cast<int>(p.x / width * columns), 0, columns - 1);
        top[k] = std::max(top[k], p.y + packing.radius(i));
    }
    return *std::min_element(top.begin(), top.end());
}

BulkWindow bulkWindow(const Packing& packing, const WindowRule& rule) {
    const Geometry& g = packing.geometry;
    const double d = packing.d;
    BulkWindow w;
    w.surfaceHeight = freeSurfaceHeight(packing, rule.columnWidth * d);
    const double wall = g.periodic() ? 0.0 : rule.wallMargin * d;
    w.rect = {wall, g.width - wall, g.floorTop() + rule.floorMargin * d, w.surfaceHeight - rule.surfaceMargin * d};
    return w;
}

PackingFraction packingFraction(const Packing& packing, const Rect& window) {
    const Geometry& g = packing.geometry;
    PackingFraction f;
    for (int i = 0; i < packing.size(); ++i) {
        const Vec2 p = packing.position[i];
        const double r = packing.radius(i);
        f.diskArea += diskRectangleArea(p, r, window);
        if (g.periodic()) {  // the part across the seam, at the image on the other side
            if (p.x - r < 0) f.diskArea += diskRectangleArea({p.x + g.width, p.y}, r, window);
            if (p.x + r > g.width) f.diskArea += diskRectangleArea({p.x - g.width, p.y}, r, window);
        }
        f.disksInWindow += window.contains(p) ? 1 : 0;
    }
    f.rho = f.diskArea / window.area();
    return f;
}

}  // namespace tapsim
