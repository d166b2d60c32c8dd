#include "Dynamics.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace tapsim {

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

// Is c + b t + a t^2 > 0 on [0, h], for c > 0? (at h, and at the vertex if
// it lies inside)
bool positiveOn(double c, double b, double a, double h) {
    if (!(c + (b + a * h) * h > 0.0)) return false;
    if (a > 0.0 && b < 0.0 && -b < 2.0 * a * h) return 4.0 * a * c > b * b;
    return true;
}

}  // namespace

double Dynamics::obstacleRoot(Vec2 dr, Vec2 v, double sigma, double horizon) const {
    const double vv = norm2(v);
    const double f0 = norm2(dr) - sigma * sigma;
    const double f1 = 2.0 * dot(dr, v);
    const double f2 = vv - g * dr.y;
    const double f3 = -g * v.y;
    const double f4 = 0.25 * g * g;
    // On [0, horizon], f4 t^4 >= 0 and f3 t^3 >= min(f3, 0) horizon t^2: a
    // lower bound of f of one degree less (two for f/t) that stays positive
    // proves no contact without the root search.
    const double f2Low = f2 + std::min(f3, 0.0) * horizon;
    if (f0 <= 1e-12 * sigma * sigma) {
        // In contact (or overlap by roundoff): work on f(t)/t, whose value
        // at 0 is f'(0), so that a tiny hop is resolved to full precision.
        if (f1 < 0.0 || (f1 == 0.0 && f2 < 0.0)) return 0.0;  // approaching: now
        if (f1 > 0.0 && f1 + f2Low * horizon > 0.0) return kNever;
        return firstDownCrossing(Poly<3>{{f1, f2, f3, f4}}, horizon);
    }
    if (positiveOn(f0, f1, f2Low, horizon)) return kNever;
    return firstDownCrossing(Poly<4>{{f0, f1, f2, f3, f4}}, horizon);
}

}  // namespace tapsim
