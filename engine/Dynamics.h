// Free flight under uniform gravity, the one place that knows it: where a
// flying disk is, how fast it goes, and when it first touches something
// (paper/model.md, "Event-driven dynamics").
//
// Units: L = m = g = 1, time sqrt(L/g). Gravity is (0, -g) on every moving
// disk; stopped disks are immovable and feel none.
//
// Every contact time is the time from now (>= 0) to the first contact, or
// +infinity for "never" (or "not before `horizon`" where one is given).
// Contacts that exist already by roundoff are handled explicitly: bodies in
// contact or overlap that approach touch at once (time 0); bodies that
// separate schedule nothing until they could touch again. Roots are taken in
// the cancellation-free form.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "Vec2.h"

namespace tapsim {

inline constexpr double kNever = std::numeric_limits<double>::infinity();

// The first t > 0 at which gap + u t + a t^2/2 reaches 0, for gap >= 0 (a
// negative gap, from roundoff, counts as 0): the distance of a body to a
// plane, approached at speed -u, with acceleration a towards (a < 0) or away
// from (a > 0) it. At gap 0 a body that approaches (u < 0, or at rest and
// pulled towards it) touches now; one that leaves comes back after its hop
// 2u/(-a) if a < 0, never otherwise.
inline double firstZero(double gap, double u, double a) {
    gap = std::max(gap, 0.0);
    if (gap == 0.0) {
        if (u < 0.0 || (u == 0.0 && a < 0.0)) return 0.0;
        return a < 0.0 ? 2.0 * u / -a : kNever;
    }
    if (a == 0.0) return u < 0.0 ? gap / -u : kNever;
    if (a < 0.0) {
        // always reaches it: t = (u + s)/(-a), s = sqrt(u^2 - 2 a gap) > |u|
        const double s = std::sqrt(u * u - 2.0 * a * gap);
        return u > 0.0 ? (u + s) / -a : 2.0 * gap / (s - u);
    }
    if (u >= 0.0) return kNever;  // pushed away and moving away
    const double disc = u * u - 2.0 * a * gap;
    if (disc < 0.0) return kNever;  // turns back before reaching it
    return 2.0 * gap / (-u + std::sqrt(disc));
}

// A plane wall of the container: the disks stay on the side n.r >= offset,
// n a unit vector pointing into the container.
struct PlaneWall {
    Vec2 n;
    double offset = 0;
    double gap(Vec2 r, double radius) const { return dot(n, r) - offset - radius; }
};

struct Dynamics {
    double g = 1.0;  // gravity's acceleration, in g (1 in the model's units)

    // Where and how fast a disk that was at r with velocity v is dt later.
    Vec2 position(Vec2 r, Vec2 v, double dt) const { return {r.x + v.x * dt, r.y + v.y * dt - 0.5 * g * dt * dt}; }
    Vec2 velocity(Vec2 v, double dt) const { return {v.x, v.y - g * dt}; }
    // The potential energy of mass m raised by dy.
    double potential(double m, double dy) const { return m * g * dy; }

    // Two moving disks (both fall alike, so their relative motion is
    // straight): dr = r1 - r2, dv = v1 - v2, contact at |dr + dv t| = sigma
    // (the sum of the radii).
    static double pairContact(Vec2 dr, Vec2 dv, double sigma) {
        const double b = dot(dr, dv);
        if (b >= 0.0) return kNever;  // flying apart (or parallel)
        const double c = norm2(dr) - sigma * sigma;
        if (c <= 0.0) return 0.0;  // in contact or roundoff overlap, approaching: now
        const double disc = b * b - norm2(dv) * c;
        if (disc <= 0.0) return kNever;  // they miss each other
        return c / (-b + std::sqrt(disc));
    }

    // A moving disk against an immovable one (a stopped disk): relative to it
    // the moving disk flies a parabola, so the contact time is the first root
    // in [0, horizon] of the quartic
    //   f(t) = (g^2/4) t^4 - g v_y t^3 + (|v|^2 - g dr_y) t^2 + 2 (dr.v) t + |dr|^2 - sigma^2,
    // dr = r_moving - r_stopped, v = v_moving. Rejected at once when the
    // disk cannot come within sigma in the horizon: over [0, horizon] the
    // distance is at least the closest approach of the straight flight
    // dr + v t less the largest drop g horizon^2/2. Otherwise the root is
    // bracketed between the extrema of f and refined; a disk in contact
    // (f(0) within roundoff of 0, or below) is handled on f(t)/t, so that a
    // disk resting on a stopped one, which touches again after a tiny hop, is
    // found at the right time.
    double obstacleContact(Vec2 dr, Vec2 v, double sigma, double horizon) const {
        const double vv = norm2(v), b = dot(dr, v);
        const double tStar = vv > 0.0 ? std::clamp(-b / vv, 0.0, horizon) : 0.0;
        const double reach = sigma + 0.5 * g * horizon * horizon;
        if (norm2(dr + tStar * v) > reach * reach) return kNever;
        return obstacleRoot(dr, v, sigma, horizon);
    }

    // A moving disk of radius R against a plane wall.
    double wallContact(const PlaneWall& w, Vec2 r, Vec2 v, double radius) const {
        return firstZero(w.gap(r, radius), dot(w.n, v), -g * w.n.y);
    }

    // When the centre, at r with velocity v, leaves the box [lo, hi]
    // (inside it, up to roundoff): the earliest crossing of its four sides,
    // a line each way and a parabola up and down.
    double boxExit(Vec2 r, Vec2 v, Vec2 lo, Vec2 hi) const {
        const double x = v.x < 0.0 ? firstZero(r.x - lo.x, v.x, 0.0) : firstZero(hi.x - r.x, -v.x, 0.0);
        const double down = firstZero(r.y - lo.y, v.y, -g);
        const double up = v.y > 0.0 ? firstZero(hi.y - r.y, -v.y, g) : kNever;
        return std::min(x, std::min(down, up));
    }

private:
    // The root search of obstacleContact, once the disk may reach the obstacle.
    double obstacleRoot(Vec2 dr, Vec2 v, double sigma, double horizon) const;
};

}  // namespace tapsim
