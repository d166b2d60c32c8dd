// Material of the disks and the Walton collision rule (paper/model.md,
// "Collision rule").
//
// Units: L = m = g = 1. A disk has its own mass m, radius R and moment of
// inertia I; the scenes' disks are homogeneous, I = q m R^2 with q = 1/2, and
// all alike (m = 1, R = d/2), but the rule takes each disk's own.
#pragma once

#include "Vec2.h"

namespace tapsim {

inline constexpr double kInertiaFactor = 0.5;  // q of I = q m R^2 (homogeneous disks)

// What the collision rule needs of a body besides its velocity and spin.
struct Body {
    double mass = 1, radius = 0.5, inertia = kInertiaFactor * 0.25;
    static Body homogeneous(double mass, double radius) { return {mass, radius, kInertiaFactor * mass * radius * radius}; }
};

struct Grains {
    double eps0 = 0.6;   // normal restitution at the critical impact speed v0
    double mu = 0.4;     // Coulomb friction coefficient
    double beta0 = 0.5;  // tangential restitution when sticking, in [-1, 1]
    double v0 = 0.02;    // critical impact speed, in sqrt(gL)
};

// Velocity-dependent normal restitution (Eq. 5), v = normal impact speed >= 0:
//   eps(v) = 1 - (1 - eps0) (v/v0)^(1/5)  for v <= v0 (viscoelastic),
//   eps(v) = eps0 (v/v0)^(-1/4)          for v >= v0 (plastic).
// Continuous at v0, eps(0) = 1, 0 < eps <= 1 for eps0 in (0, 1]; for eps0 = 0
// impacts faster than v0 are perfectly plastic (eps = 0).
double restitution(const Grains& g, double v);

// Tangential restitution (Eqs. 1, 2) given the normal and tangential parts of
// the contact-point relative velocity, vn = n.v_r < 0 (approaching) and
// vt = t.v_r, the restitution eps of this impact and the ratio M/M_t of the
// normal and tangential effective masses (1 + 1/q for equal homogeneous
// disks and for a disk against an immovable body):
//   beta = min{beta0, -1 + mu (M/M_t)(1 + eps) |vn| / |vt|},
// i.e. Coulomb sliding below the critical angle gamma0 and sticking with
// beta0 above it (cot gamma = vn / |vt|). Returns beta0 when vt = 0.
double tangentialRestitution(const Grains& g, double eps, double vn, double vt, double massRatio);

// Velocity changes of one collision. All fields are increments.
struct Kick {
    Vec2 dv1, dv2;
    double dw1 = 0, dw2 = 0;
};

// Disk-disk collision. n: unit vector from the centre of disk 2 to that of
// disk 1, at contact; v1, v2, w1, w2 just before; b1, b2 the bodies. With the
// effective masses M = m1 m2/(m1 + m2) and 1/M_t = 1/m1 + 1/m2 + R1^2/I1 + R2^2/I2
// the impulse on disk 1 is
//   dP = -(1 + eps) M vn n - (1 + beta) M_t vt t,   t = perp(n),
// of the contact-point relative velocity v_r = (v1 - v2) - (R1 w1 + R2 w2) t,
// and each spin changes by -(R/I) t.dP. So exactly (up to roundoff)
// n.v_r' = -eps n.v_r and t.v_r' = -beta t.v_r; linear momentum and the
// angular momentum about the contact point are conserved. Disks that do not
// approach (n.(v1 - v2) >= 0) exchange no impulse: the Kick is zero
// (roundoff gives such contacts where perfectly plastic grains, eps = 0,
// stay touching; eps(v) is defined for v >= 0 only).
Kick collideDisks(const Grains& g, Vec2 n, Vec2 v1, double w1, const Body& b1, Vec2 v2, double w2, const Body& b2);

// Disk against an immovable body (wall, floor or stopped disk): the same rule
// with infinite mass on the other side (M = m, 1/M_t = 1/m + R^2/I). n: unit
// vector from the body into the disk; v, w before. Only dv1 and dw1 of the
// result are set; zero if the disk does not approach (n.v >= 0).
Kick collideWithImmovable(const Grains& g, Vec2 n, Vec2 v, double w, const Body& b);

}  // namespace tapsim
