// Perfect lattices of disks of diameter d standing on the floor y = 0 of a
// box whose side walls are at x = 0 and x = width (tests only).
#pragma once

#include <cmath>
#include <vector>

#include "Packing.h"
#include "Vec2.h"

namespace tapsim::test {

// Equal disks of diameter d at the given centres, between side walls at
// x = 0 and x = width on a flat floor.
inline Packing equalDisks(std::vector<Vec2> positions, double d, double width) {
    const int n = static_cast<int>(positions.size());
    Geometry box;
    box.width = width;
    return {std::move(positions), equalBodies(n, d), std::vector<int>(static_cast<std::size_t>(n), 0), box, d};
}

struct Lattice {
    std::vector<Vec2> positions;
    double d = 0, width = 0;
    double topCentre = 0;  // height of the highest row of centres
    Packing packing() const { return equalDisks(positions, d, width); }
};

// Triangular (hexagonal) packing: `columns` disks per row, rows sqrt(3)/2 d
// apart, odd rows shifted by d/2; width = (columns + 1/2) d.
inline Lattice hexagonalLattice(int columns, int rows, double d) {
    Lattice l{{}, d, (columns + 0.5) * d, 0};
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i) {
            const Vec2 p{0.5 * d + i * d + (j % 2) * 0.5 * d, 0.5 * d + j * (std::sqrt(3.0) / 2) * d};
            l.positions.push_back(p);
            l.topCentre = p.y;
        }
    return l;
}

// Square packing: disks on the grid (d/2 + i d, d/2 + j d); width = columns d.
inline Lattice squareLattice(int columns, int rows, double d) {
    Lattice l{{}, d, columns * d, 0};
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i) {
            l.positions.push_back({0.5 * d + i * d, 0.5 * d + j * d});
            l.topCentre = l.positions.back().y;
        }
    return l;
}

}  // namespace tapsim::test
