// One static pile as every layer sees it (paper/model.md, "The system"): where
// each disk is, what it is (its body and species) and the box around it. The
// engine settles it, the store keeps it, the analysis measures it; it is made
// from a scene by one factory (engine/System.h).
//
// Units: L = m = g = 1; d is the scene's nominal diameter (the diameter of
// equal disks, the number-mean diameter of a mixture), the unit in which
// margins, cut-offs and the mobility are given.
#pragma once

#include <vector>

#include "Geometry.h"
#include "Grains.h"
#include "Vec2.h"

namespace tapsim {

struct Packing {
    std::vector<Vec2> position;  // disk centres, x in [0, width)
    std::vector<Body> body;      // radius, mass and moment of inertia of each disk
    std::vector<int> species;    // each disk's species, an index into the scene's (0 for equal disks)
    Geometry geometry;
    double d = 0;                // nominal diameter, L
    // The smallest and largest radius the scene's sizes can give (L), the
    // same for every packing of a scene (a continuous distribution's runs
    // draw other extremes); 0: those of these disks.
    double rMin = 0, rMax = 0;

    int size() const { return static_cast<int>(position.size()); }
    double radius(int i) const { return body[static_cast<std::size_t>(i)].radius; }
};

// n equal homogeneous disks of diameter d and mass 1: the bodies of every
// scene without "species".
inline std::vector<Body> equalBodies(int n, double d) {
    return std::vector<Body>(static_cast<std::size_t>(n), Body::homogeneous(1.0, 0.5 * d));
}

}  // namespace tapsim
