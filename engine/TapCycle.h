// One tap = dilation, random kick, re-settling (paper/model.md, "One tap") and the
// initial packing (random insertion, settling from rest).
#pragma once

#include <cstdint>
#include <vector>

#include "Random.h"
#include "Scene.h"
#include "Settler.h"
#include "System.h"

namespace tapsim {

// Random sequential insertion of the scene's N disks (their sizes from
// drawSizes, in that order), each entirely inside [0, width] x [floor top,
// fillHeight] (x in [0, width) between periodic sides, pairs apart across
// the seam), none overlapping; at rest, with their bodies and species, in
// rows of the largest diameter, each left to right. Throws InputError if the
// disks do not fit after 10^4 N attempts.
DiskSet randomInsertion(const Scene& scene, std::uint64_t seed, RandomStream& rng);

// y -> (1 + xi) y for every centre. Never creates an overlap.
void dilate(DiskSet& disks, double xi);

// The random kick of a tap, with <dEp> = m g xi <y> (<y>: mean height before
// the dilation, passed as meanHeight; m, I each disk's own):
// v_T = sqrt(2 <dEp>/m), w_T = sqrt(2 <dEp>/I); for each disk in index order
// v_x, v_y in [-2 v_T, 2 v_T) and w in [-2 w_T, 2 w_T) are drawn (Uniform) or
// v_x, v_y, w normal with standard deviations 2 v_T / sqrt(3), 2 w_T / sqrt(3),
// the same variances (Gaussian); then the velocity of the centre of mass is
// subtracted.
void randomKick(DiskSet& disks, double xi, double meanHeight, KickDistribution kick, RandomStream& rng);

// The study's tap (paper/model.md, "One tap"): dilation by the scene's xi of
// the tap, then the random kick of its kind.
class DilationKick : public TapProtocol {
public:
    explicit DilationKick(const Scene& scene) : scene_(scene) {}
    void shake(DiskSet& disks, int tap, RandomStream& rng) const override;

private:
    const Scene& scene_;
};

// Mean height of the disk centres, L.
double centreOfMassHeight(const std::vector<Vec2>& positions);

// The initial packing of run seed `seed`: insertion, then settling from rest.
SettleStats settleFromInsertion(DiskSet& disks, const Scene& scene, std::uint64_t seed,
                                const Numerics& numerics = {});

// Tap `tap` (0 = the zero tap) of run seed `seed`, applied to the static
// packing in `disks`: its random stream depends on (seed, tap) only.
SettleStats applyTap(DiskSet& disks, const Scene& scene, std::uint64_t seed, int tap,
                     const Numerics& numerics = {});

}  // namespace tapsim
