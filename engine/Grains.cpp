#include "Grains.h"

#include <algorithm>
#include <cmath>

namespace tapsim {

double restitution(const Grains& g, double v) {
    const double r = v / g.v0;
    if (r <= 1.0) return 1.0 - (1.0 - g.eps0) * std::pow(r, 0.2);
    return g.eps0 * std::pow(r, -0.25);
}

double tangentialRestitution(const Grains& g, double eps, double vn, double vt) {
    const double avt = std::fabs(vt);
    if (avt == 0.0) return g.beta0;
    const double q = kInertiaFactor;
    const double sliding = -1.0 + g.mu * (1.0 + 1.0 / q) * (1.0 + eps) * std::fabs(vn) / avt;
    return std::min(g.beta0, sliding);
}

// Both rules share one form: with reduced mass M (m/2 for two disks, m against
// an immovable body), the impulse on the first body is
//   dP = -M (1 + eps) vn n - M q (1 + beta)/(1 + q) vt t,
// and each disk's spin changes by -(2/(q m d)) t.dP.

Kick collideDisks(const Grains& g, double d, Vec2 n, Vec2 v1, Vec2 v2, double w1, double w2) {
    const double q = kInertiaFactor;
    const Vec2 t = perp(n);
    const Vec2 dv = v1 - v2;
    const double vn = dot(n, dv);
    const double vt = dot(t, dv) - 0.5 * d * (w1 + w2);
    if (!(vn < 0.0)) return Kick{};
    const double eps = restitution(g, -vn);
    const double beta = tangentialRestitution(g, eps, vn, vt);
    const double M = 0.5;  // reduced mass m/2
    const Vec2 dP = (-M * (1.0 + eps) * vn) * n + (-M * q * (1.0 + beta) / (1.0 + q) * vt) * t;
    const double dw = -2.0 / (q * d) * dot(t, dP);
    return Kick{dP, -dP, dw, dw};
}

Kick collideWithImmovable(const Grains& g, double d, Vec2 n, Vec2 v, double w) {
    const double q = kInertiaFactor;
    const Vec2 t = perp(n);
    const double vn = dot(n, v);
    const double vt = dot(t, v) - 0.5 * d * w;
    if (!(vn < 0.0)) return Kick{};
    const double eps = restitution(g, -vn);
    const double beta = tangentialRestitution(g, eps, vn, vt);
    const Vec2 dP = (-(1.0 + eps) * vn) * n + (-q * (1.0 + beta) / (1.0 + q) * vt) * t;
    return Kick{dP, {}, -2.0 / (q * d) * dot(t, dP), 0.0};
}

}  // namespace tapsim
