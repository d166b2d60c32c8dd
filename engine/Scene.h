// A scene: one simulation set (paper/model.md), as the physics reads it. Plain
// values only: it is read from its JSON file (keys and units: data/README.md)
// by engine/store/SceneFile.h, which keeps the JSON beside it. Everything
// that determines the results of a run is here; a run adds only its index.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "Geometry.h"
#include "Grains.h"
#include "Settler.h"

namespace tapsim {

// From tap `fromTap` on (until the next step), the intensity is xi.
struct IntensityStep {
    int fromTap = 0;
    double xi = 0;  // dimensionless; 0.03 is "3 %"
};

// How the kick of a tap draws each velocity component and spin: uniform in
// [-2 v_T, 2 v_T] (the study's), or normal with the same variance, 4 v_T^2 / 3
// (the study says the distribution does not matter; this measures it).
enum class KickDistribution { Uniform, Gaussian };

// The sizes of the disks (paper/model.md, "The system"): all of diameter d
// (the study's), a list of species drawn in their number fractions, or a
// continuous distribution of mean d and relative standard deviation
// `dispersity` (uniform, or normal truncated at two of its standard
// deviations). Disks are of one material: mass proportional to area.
enum class SizeKind { Equal, Species, Uniform, Gaussian };
struct SpeciesSpec {
    double d = 0;         // diameter, L
    double fraction = 0;  // share of the N disks
};
struct Sizes {
    SizeKind kind = SizeKind::Equal;
    std::vector<SpeciesSpec> species;  // SizeKind::Species
    double dispersity = 0;             // SizeKind::Uniform and Gaussian: std(d) / mean(d)
};

// The box: its width, its sides and its floor (engine/Geometry.h). A rough
// floor is a row of fixed disks of diameter floorD on the plane floor, as
// many as fit the width at about floorSpacing centre to centre (the spacing
// is rounded so that a whole number of them spans the width).
struct BoxSpec {
    double width = 1.0;  // L
    Sides sides = Sides::Walls;
    bool roughFloor = false;
    double floorD = 0, floorSpacing = 0;  // L
};

// The most runs a scene may have ("runs" is in [1, kMaxRuns]).
inline constexpr int kMaxRuns = 100'000;

struct Scene {
    std::string description;
    // The model version it runs under (engine/ModelVersion.h): the key
    // "model", else the version the scene is read for. It is stored and
    // hashed beside SceneFile::simulation, not in it, so a scene that names the
    // version it is read for has the same runs as one that does not.
    std::string model;
    Grains grains;
    int N = 1000;
    double d = 0.01784;       // nominal diameter (equal disks: their diameter; else the number-mean), L
    Sizes sizes;
    BoxSpec box;
    double fillHeight = 0.5;  // random insertion into [0, width] x [0, fillHeight], L
    std::vector<IntensityStep> intensity;
    int taps = 0;  // taps after the zero tap: t = 1 .. taps
    std::uint64_t seed = 0;
    int runs = 1;
    std::vector<int> keepPositions;  // sorted, unique taps whose positions are kept
    StoppingRules stopping;
    KickDistribution kick = KickDistribution::Uniform;

    double xiAt(int tap) const {
        double xi = intensity.front().xi;
        for (const auto& s : intensity)
            if (tap >= s.fromTap) xi = s.xi;
        return xi;
    }
    bool keepsPositionsAt(int tap) const {
        return std::binary_search(keepPositions.begin(), keepPositions.end(), tap);
    }
};

// Stored packings are static: every disk inside the box and no two
// overlapping by more than this, in d (data/README.md, "Run file").
inline constexpr double kPackingTolerance = 1e-9;

}  // namespace tapsim
