// When does a flying disk touch something? Pure kernels of the event-driven
// engine. Units: L = g = 1; gravity (0, -1) acts on every moving disk.
//
// Every kernel returns the time from now (>= 0) to the first contact, or
// +infinity for "never" (or "not before `horizon`" where a horizon is given).
// Contacts that already exist by roundoff are handled explicitly: bodies in
// contact or overlap that approach collide at once (time 0); bodies that
// separate schedule nothing until they could touch again. All roots are taken
// in the cancellation-free form.
#pragma once

#include <limits>

#include "Vec2.h"

namespace tapsim {

inline constexpr double kNever = std::numeric_limits<double>::infinity();

// Two moving disks (both fall alike, so their relative motion is straight).
// dr = r1 - r2, dv = v1 - v2, d = diameter. Root of |dr + dv t|^2 = d^2.
double pairContactTime(Vec2 dr, Vec2 dv, double d);

// A moving disk against an immovable one (a stopped disk): relative to it
// the moving disk flies a parabola, so the contact time is the first root of
//   f(t) = t^4/4 - dv_y t^3 + (|dv|^2 - dr_y) t^2 + 2 (dr.dv) t + |dr|^2 - d^2
// in [0, horizon]. dr = r_moving - r_stopped, dv = v_moving. The root is
// bracketed between the extrema of f (roots of the cubic f') and refined; a
// disk in contact (f(0) within roundoff of 0, or below) is handled on f(t)/t, so that a
// disk resting on a stopped one, which touches again after a tiny hop, is
// found at the right time.
double obstacleContactTime(Vec2 dr, Vec2 dv, double d, double horizon);

// Time until a height above a level, gap >= 0 (clamped from roundoff),
// moving with vertical velocity vy under gravity, comes down to zero: the
// positive root of gap + vy t - t^2/2 = 0. Finite for every input. Used for
// the floor (gap = y - d/2) and for crossing a cell's lower edge.
double fallTime(double gap, double vy);

// Time until a body moving up with vy rises by `rise` >= 0 under gravity:
// the smaller root of vy t - t^2/2 = rise, or +infinity if its apex is lower.
double riseTime(double rise, double vy);

// Floor contact: gap = y - d/2 (may be slightly negative from roundoff).
// Resting or approaching bodies in contact collide at once.
double floorContactTime(double gap, double vy);

// Straight motion towards a wall at distance gap (>= 0 up to roundoff),
// approach speed u (> 0 towards the wall): gap/u, 0 in contact, never if u <= 0.
double wallContactTime(double gap, double u);

}  // namespace tapsim
