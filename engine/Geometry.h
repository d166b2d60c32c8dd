// The container of a pile (paper/model.md, "The box"): a floor at y = 0, the
// sides at x = 0 and x = width, an open top. The sides are plane walls or one
// period (a disk leaving at x = width comes back at x = 0, and pairs touch
// across the seam); the floor is flat, or rough: a row of fixed disks on it,
// immovable for every rule, that a pile cannot lay a crystal on.
//
// Units: L.
#pragma once

#include <vector>

#include "Dynamics.h"
#include "Vec2.h"

namespace tapsim {

enum class Sides : unsigned char { Walls, Periodic };

struct Geometry {
    double width = 1.0;
    Sides sides = Sides::Walls;
    // A rough floor: the centres of its fixed disks and their radius (no
    // disk: a flat floor). The plane floor stays under them.
    std::vector<Vec2> floorDisks;
    double floorRadius = 0;

    bool periodic() const { return sides == Sides::Periodic; }
    bool rough() const { return !floorDisks.empty(); }
    // The plane walls, in the order of their partner codes: the floor, then
    // the left and the right wall unless the sides are periodic.
    std::vector<PlaneWall> walls() const {
        if (periodic()) return {{{0, 1}, 0.0}};
        return {{{0, 1}, 0.0}, {{1, 0}, 0.0}, {{-1, 0}, -width}};
    }
    // a - b, its x taken to the nearest image across the period: for points
    // within the period (or half a period outside it) the shortest
    // separation. Between plane walls simply a - b.
    Vec2 separation(Vec2 a, Vec2 b) const {
        Vec2 s = a - b;
        if (periodic()) {
            if (s.x > 0.5 * width) s.x -= width;
            else if (s.x < -0.5 * width) s.x += width;
        }
        return s;
    }
    // x brought into [0, width) across the period (one period at most; x
    // unchanged between plane walls).
    double wrap(double x) const {
        if (!periodic()) return x;
        if (x < 0.0) x += width;
        else if (x >= width) x -= width;
        return x < width ? x : 0.0;  // (-tiny + width rounds to width)
    }
    // The top of the floor: 0, or the top of the rough floor's disks.
    double floorTop() const { return rough() ? floorDisks.front().y + floorRadius : 0.0; }
};

}  // namespace tapsim
