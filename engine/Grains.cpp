#include "Grains.h"

#include <algorithm>
#include <cmath>

namespace tapsim {

double restitution(const Grains& g, double v) {
    const double r = v / g.v0;
    // r^(1/5) has no cheaper exact form: a fifth root by exponent split and
    // four Newton steps measured 1.9 x slower than glibc's pow here (93
    // against 50 ns) and 2e-8 off it.
    if (r <= 1.0) return 1.0 - (1.0 - g.eps0) * std::pow(r, 0.2);
    return g.eps0 / std::sqrt(std::sqrt(r));  // r^(-1/4), two correctly rounded roots
}

double tangentialRestitution(const Grains& g, double eps, double vn, double vt, double massRatio) {
    const double avt = std::fabs(vt);
    if (avt == 0.0) return g.beta0;
    const double sliding = -1.0 + g.mu * massRatio * (1.0 + eps) * std::fabs(vn) / avt;
    return std::min(g.beta0, sliding);
}

namespace {

// The rule of both kinds of collision: the impulse on the first body from
// the contact-point relative velocity (vn, vt) and the effective masses.
Vec2 impulse(const Grains& g, Vec2 n, double vn, double vt, double M, double Mt) {
    const double eps = restitution(g, -vn);
    const double beta = tangentialRestitution(g, eps, vn, vt, M / Mt);
    return (-(1.0 + eps) * M * vn) * n + (-(1.0 + beta) * Mt * vt) * perp(n);
}

}  // namespace

Kick collideDisks(const Grains& g, Vec2 n, Vec2 v1, double w1, const Body& b1, Vec2 v2, double w2, const Body& b2) {
    const Vec2 t = perp(n);
    const Vec2 dv = v1 - v2;
    const double vn = dot(n, dv);
    if (!(vn < 0.0)) return Kick{};
    const double vt = dot(t, dv) - (b1.radius * w1 + b2.radius * w2);
    const double M = b1.mass * b2.mass / (b1.mass + b2.mass);
    const double Mt = 1.0 / (1.0 / b1.mass + 1.0 / b2.mass + b1.radius * b1.radius / b1.inertia +
                             b2.radius * b2.radius / b2.inertia);
    const Vec2 dP = impulse(g, n, vn, vt, M, Mt);
    const double tP = dot(t, dP);
    return Kick{(1.0 / b1.mass) * dP, (-1.0 / b2.mass) * dP, -b1.radius / b1.inertia * tP,
                -b2.radius / b2.inertia * tP};
}

Kick collideWithImmovable(const Grains& g, Vec2 n, Vec2 v, double w, const Body& b) {
    const Vec2 t = perp(n);
    const double vn = dot(n, v);
    if (!(vn < 0.0)) return Kick{};
    const double vt = dot(t, v) - b.radius * w;
    const double Mt = 1.0 / (1.0 / b.mass + b.radius * b.radius / b.inertia);
    const Vec2 dP = impulse(g, n, vn, vt, b.mass, Mt);
    return Kick{(1.0 / b.mass) * dP, {}, -b.radius / b.inertia * dot(t, dP), 0.0};
}

}  // namespace tapsim
