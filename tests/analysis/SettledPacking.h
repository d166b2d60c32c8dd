// The packing the analysis tests and benchmark work on: the standard scene
// (N = 1000, grains A) settled from rest with seed 1 and given its zero tap
// at xi = 3 %. Computed once per program.
#pragma once

#include <vector>

#include "Random.h"
#include "Scene.h"
#include "TapCycle.h"
#include "Vec2.h"

namespace tapsim {

inline const Scene& standardScene() {
    static const Scene scene = [] {
        Scene s;
        s.intensity = {{0, 0.03}};
        return s;
    }();
    return scene;
}

inline const std::vector<Vec2>& settledPacking() {
    static const std::vector<Vec2> positions = [] {
        DiskSet disks;
        const auto seed = runSeed(1, 0);
        settleFromInsertion(disks, standardScene(), seed);
        applyTap(disks, standardScene(), seed, 0);
        return disks.position;
    }();
    return positions;
}

}  // namespace tapsim
