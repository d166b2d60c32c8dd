// The one factory from a scene to what a run simulates (paper/model.md, "The
// system"): the box, the disks' bodies and the tap protocol. A new scene
// option is a branch of the scene parser (engine/store/SceneFile.cpp), a
// branch here and its own code.
#pragma once

#include <memory>
#include <vector>

#include "Geometry.h"
#include "Grains.h"
#include "Random.h"
#include "Scene.h"
#include "Settler.h"

namespace tapsim {

// The box of a scene: its width and sides, and a rough floor's row of fixed
// disks: n = round(width / floorSpacing) of diameter floorD, centres at
// ((k + 1/2) width / n, floorD / 2), k = 0 .. n - 1 (evenly spaced, so that
// the row is the same across a periodic seam).
Geometry geometryOf(const Scene& scene);

// The body of a disk of the scene of this diameter (L): homogeneous, of one
// material, mass proportional to area with the mean mass of the scene's size
// distribution 1: m = D^2 / <D^2>. Equal disks weigh exactly 1.
Body bodyOf(const Scene& scene, double diameter);

// <D^2> of the scene's size distribution, L^2: d^2 for equal disks, the
// fraction-weighted mean over species, d^2 (1 + dispersity^2) for the
// continuous ones.
double meanSquareDiameter(const Scene& scene);

// The largest and the smallest diameter the scene's distribution can give, L.
double largestDiameter(const Scene& scene);
double smallestDiameter(const Scene& scene);

// The diameters and species of the N disks of one run, in insertion order,
// from the run's Sizes stream: for species, round(fraction N) of each
// (largest remainders, so they sum to N) in a random order (Fisher-Yates);
// uniform: d (1 + sqrt(3) dispersity (2u - 1)); Gaussian: d + sigma z, z a
// standard normal redrawn while |z| > 2 and sigma the parent's standard
// deviation that gives the truncated normal dispersity d. Equal disks draw
// nothing.
struct DrawnSizes {
    std::vector<double> diameter;
    std::vector<int> species;
};
DrawnSizes drawSizes(const Scene& scene, std::uint64_t seed);

// How a tap shakes a static pile before it re-settles. One protocol so far:
// the study's dilation and random kick (TapCycle.h).
class TapProtocol {
public:
    virtual ~TapProtocol() = default;
    // Shakes the static packing `disks` for tap `tap` (its random stream is
    // given: it depends on the run's seed and the tap only).
    virtual void shake(DiskSet& disks, int tap, RandomStream& rng) const = 0;
};
std::unique_ptr<TapProtocol> tapProtocolOf(const Scene& scene);

}  // namespace tapsim
