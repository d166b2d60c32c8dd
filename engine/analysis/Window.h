// The bulk window and the packing fraction inside it (paper/model.md, "Bulk
// window and packing fraction").
//
// Geometry (Geometry.h): the floor's top at y_f (0 on a flat floor, the top of
// a rough floor's disks), the sides at x = 0 and x = width, open top; lengths
// in L, margins in the nominal diameter d. Between side walls the window is
// the rectangle
//     [wallMargin d, width - wallMargin d] x [y_f + floorMargin d, h_s - surfaceMargin d],
// with periodic sides it spans the full period [0, width] (no wall, no
// margin); h_s is the free surface found from the packing (freeSurfaceHeight).
// rho is the exact area of the pile's disks (each of its own radius) inside
// the window over the window's area; with periodic sides a disk across the
// seam adds the part of it on the other side (its image one period away).
// A rough floor's disks lie below y_f and never count.
#pragma once

#include <vector>

#include "Packing.h"
#include "Vec2.h"

namespace tapsim {

struct Rect {
    double xLo = 0, xHi = 0, yLo = 0, yHi = 0;  // L
    double area() const { return (xHi - xLo) * (yHi - yLo); }
    bool contains(Vec2 p) const { return p.x >= xLo && p.x < xHi && p.y >= yLo && p.y < yHi; }
};

// Area of the disk |p - c| <= r inside the rectangle w (L^2), exactly:
//     A = integral over u in [xLo, xHi] of |[yLo, yHi] ^ [c.y - h(u), c.y + h(u)]| du,
//     h(u) = sqrt(r^2 - (u - c.x)^2).
// The u axis is cut where a horizontal edge meets the circle (h = |yLo - c.y|,
// |yHi - c.y|); on each piece the top of the chord is either yHi or c.y + h and
// its bottom either yLo or c.y - h, and the integral of h is
// H(s) = (s sqrt(r^2 - s^2) + r^2 asin(s / r)) / 2.
double diskRectangleArea(Vec2 c, double r, const Rect& w);

// The free surface h_s (L): the width is cut into equal columns no narrower
// than columnWidth (L; one column if the box is narrower); the top of a column
// is the highest disk top (y_i + r_i) among the centres in it, the floor's top
// y_f for an empty column; h_s is the lowest column top, so that the surface
// lies above h_s everywhere across the box.
double freeSurfaceHeight(const Packing& packing, double columnWidth);

// Margins in units of d; columnWidth in units of d; wallMargin only between side walls.
struct WindowRule {
    double wallMargin = 3.0;
    double floorMargin = 3.0;
    double surfaceMargin = 4.0;
    double columnWidth = 2.0;
};

struct BulkWindow {
    Rect rect;                 // L; empty (yHi <= yLo) if the packing is too shallow
    double surfaceHeight = 0;  // h_s, L
};

BulkWindow bulkWindow(const Packing& packing, const WindowRule& rule);

struct PackingFraction {
    double rho = 0;        // disk area in the window / window area
    double diskArea = 0;   // L^2
    int disksInWindow = 0; // disks whose centre lies in the window (rect.contains)
};

// Requires a non-empty window.
PackingFraction packingFraction(const Packing& packing, const Rect& window);

}  // namespace tapsim
