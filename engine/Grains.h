// Material of the disks and the Walton collision rule (MODEL.md, Eqs. 1-5).
//
// Units: L = m = g = 1. Every disk has mass m = 1, diameter d and moment of
// inertia I = q m (d/2)^2 with q = 1/2 (homogeneous disks).
#pragma once

#include "Vec2.h"

namespace tapsim {

inline constexpr double kInertiaFactor = 0.5;  // q of I = q m (d/2)^2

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
// vt = t.v_r, and the restitution eps of this impact:
//   beta = min{beta0, -1 + mu (1 + 1/q)(1 + eps) |vn| / |vt|},
// i.e. Coulomb sliding below the critical angle gamma0 and sticking with
// beta0 above it (cot gamma = vn / |vt|). Returns beta0 when vt = 0.
double tangentialRestitution(const Grains& g, double eps, double vn, double vt);

// Velocity changes of one collision. All fields are increments.
struct Kick {
    Vec2 dv1, dv2;
    double dw1 = 0, dw2 = 0;
};

// Disk-disk collision. n: unit vector from the centre of disk 2 to that of
// disk 1, at contact; v1, v2, w1, w2 just before; d the diameter. Disks that
// do not approach (n.(v1 - v2) >= 0) exchange no impulse: the Kick is zero
// (roundoff gives such contacts where perfectly plastic grains, eps = 0, stay
// touching; eps(v) is defined for v >= 0 only). Otherwise, exactly (up to
// roundoff) n.v_r' = -eps n.v_r and t.v_r' = -beta t.v_r with
// v_r = (v1 - v2) - (d/2)(w1 + w2) t, t = perp(n); linear momentum and the
// angular momentum about the contact point are conserved.
Kick collideDisks(const Grains& g, double d, Vec2 n, Vec2 v1, Vec2 v2, double w1, double w2);

// Disk against an immovable body (wall, floor or stopped disk): the same rule
// with infinite mass on the other side. n: unit vector from the body into the
// disk; v, w before. Only dv1 and dw1 of the result are set; zero if the disk
// does not approach (n.v >= 0).
Kick collideWithImmovable(const Grains& g, double d, Vec2 n, Vec2 v, double w);

}  // namespace tapsim
