#include "FlightTimes.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace tapsim {

double pairContactTime(Vec2 dr, Vec2 dv, double d) {
    const double b = dot(dr, dv);
    if (b >= 0.0) return kNever;  // flying apart (or parallel)
    const double c = norm2(dr) - d * d;
    if (c <= 0.0) return 0.0;  // in contact or roundoff overlap, approaching: now
    const double a = norm2(dv);
    const double disc = b * b - a * c;
    if (disc <= 0.0) return kNever;  // they miss each other
    return c / (-b + std::sqrt(disc));
}

double fallTime(double gap, double vy) {
    gap = std::max(gap, 0.0);
    const double s = std::sqrt(vy * vy + 2.0 * gap);
    return vy > 0.0 ? vy + s : (s > vy ? 2.0 * gap / (s - vy) : 0.0);
}

double riseTime(double rise, double vy) {
    if (vy <= 0.0) return kNever;
    const double disc = vy * vy - 2.0 * rise;
    if (disc < 0.0) return kNever;  // the apex stays below
    return 2.0 * std::max(rise, 0.0) / (vy + std::sqrt(disc));
}

double floorContactTime(double gap, double vy) {
    if (gap <= 0.0) return vy > 0.0 ? 2.0 * vy : 0.0;  // in contact: hop, or now
    return fallTime(gap, vy);
}

double wallContactTime(double gap, double u) {
    if (u <= 0.0) return kNever;
    return gap <= 0.0 ? 0.0 : gap / u;
}

namespace {

// Polynomial of degree D: c[0] + c[1] t + ... + c[D] t^D.
template <int D>
struct Poly {
    std::array<double, D + 1> c{};
    double operator()(double t) const {
        double s = c[D];
        for (int k = D - 1; k >= 0; --k) s = s * t + c[k];
        return s;
    }
    Poly<D - 1> derivative() const {
        Poly<D - 1> p;
        for (int k = 1; k <= D; ++k) p.c[k - 1] = k * c[k];
        return p;
    }
};

// Root of p in [a, b] where p(a) and p(b) differ in sign: Newton steps kept
// inside the bracket (started from the secant point), bisection where Newton
// would leave it; stops when a step no longer changes the iterate.
template <int D>
double refineRoot(const Poly<D>& p, double a, double b) {
    const auto dp = p.derivative();
    double fa = p(a);
    const double fb = p(b);
    double t = a - fa * (b - a) / (fb - fa);
    if (!(t > a && t < b)) t = 0.5 * (a + b);
    for (int it = 0; it < 100; ++it) {
        const double f = p(t);
        if (f == 0.0) return t;
        if ((f > 0.0) == (fa > 0.0)) {
            a = t;
            fa = f;
        } else {
            b = t;
        }
        const double slope = dp(t);
        double next = slope != 0.0 ? t - f / slope : 0.5 * (a + b);
        if (!(next > a && next < b)) next = 0.5 * (a + b);
        if (std::fabs(next - t) <= 2.0 * std::numeric_limits<double>::epsilon() * std::fabs(t) ||
            b - a <= 4.0 * std::numeric_limits<double>::epsilon() * std::fabs(b))
            return next;
        t = next;
    }
    return t;
}

// Roots of p in the open interval (lo, hi), ascending; returns their count.
int rootsIn(const Poly<1>& p, double lo, double hi, double* out) {
    if (p.c[1] == 0.0) return 0;
    const double t = -p.c[0] / p.c[1];
    if (t > lo && t < hi) {
        out[0] = t;
        return 1;
    }
    return 0;
}

int rootsIn(const Poly<2>& p, double lo, double hi, double* out) {
    const double a = p.c[2], b = p.c[1], c = p.c[0];
    if (a == 0.0) return rootsIn(Poly<1>{{c, b}}, lo, hi, out);
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0.0) return 0;
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    double r[2] = {q / a, q != 0.0 ? c / q : q / a};
    if (r[0] > r[1]) std::swap(r[0], r[1]);
    int n = 0;
    for (double t : r)
        if (t > lo && t < hi && (n == 0 || t != out[n - 1])) out[n++] = t;
    return n;
}

// Higher degrees: p is monotone between the roots of p', so each such
// interval holds at most one root, found by bracketing.
template <int D>
int rootsIn(const Poly<D>& p, double lo, double hi, double* out) {
    double crit[D + 1];
    int m = rootsIn(p.derivative(), lo, hi, crit + 1);
    crit[0] = lo;
    crit[m + 1] = hi;
    int n = 0;
    double fa = p(lo);
    for (int k = 0; k <= m; ++k) {
        const double fb = p(crit[k + 1]);
        if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0))
            out[n++] = refineRoot(p, crit[k], crit[k + 1]);
        else if (fb == 0.0 && k < m)
            out[n++] = crit[k + 1];
        fa = fb;
    }
    return n;
}

// First t in (0, horizon] where p, positive just after 0, falls to zero.
// p is monotone between its extrema, so the first descending crossing is
// bracketed by [extremum or 0, next extremum or horizon].
template <int D>
double firstDownCrossing(const Poly<D>& p, double horizon) {
    double crit[D + 1];
    const int m = rootsIn(p.derivative(), 0.0, horizon, crit + 1);
    crit[0] = 0.0;
    crit[m + 1] = horizon;
    double fa = p(0.0);
    for (int k = 0; k <= m; ++k) {
        const double fb = p(crit[k + 1]);
        if (fa > 0.0 && fb <= 0.0) return fb == 0.0 ? crit[k + 1] : refineRoot(p, crit[k], crit[k + 1]);
        fa = fb;
    }
    return kNever;
}

}  // namespace

double obstacleContactTime(Vec2 dr, Vec2 dv, double d, double horizon) {
    const double dist = norm(dr);
    // Cheap rejection: |dr(t)| >= |dr| - |dv| t - t^2/2 stays above d.
    const double speed = norm(dv);
    if (dist - speed * horizon - 0.5 * horizon * horizon > d) return kNever;
    const double f0 = norm2(dr) - d * d;
    const double f1 = 2.0 * dot(dr, dv);
    const double f2 = norm2(dv) - dr.y;
    const double f3 = -dv.y;
    const double f4 = 0.25;
    if (f0 <= 1e-12 * d * d) {
        // In contact (or overlap by roundoff): work on f(t)/t, whose value
        // at 0 is f'(0), so that a tiny hop is resolved to full precision.
        if (f1 < 0.0 || (f1 == 0.0 && f2 < 0.0)) return 0.0;  // approaching: now
        return firstDownCrossing(Poly<3>{{f1, f2, f3, f4}}, horizon);
    }
    return firstDownCrossing(Poly<4>{{f0, f1, f2, f3, f4}}, horizon);
}

}  // namespace tapsim
