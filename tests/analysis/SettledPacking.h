// The packing the analysis tests and benchmark work on: the standard scene
// (N = 1000, grains A) settled from rest with seed 1 and given its zero tap
// at xi = 3 %. Computed once per program.
#pragma once

#include <vector>

#include "Packing.h"
#include "Random.h"
#include "Scene.h"
#include "System.h"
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

inline const Packing& settledPacking() {
    static const Packing packing = [] {
        const Scene& scene = standardScene();
        DiskSet disks;
        const auto seed = runSeed(1, 0);
        settleFromInsertion(disks, scene, seed);
        applyTap(disks, scene, seed, 0);
        return Packing{disks.position, disks.body, disks.species, geometryOf(scene), scene.d};
    }();
    return packing;
}

}  // namespace tapsim
