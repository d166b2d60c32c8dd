#include "System.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "TapCycle.h"

namespace tapsim {

Geometry geometryOf(const Scene& scene) {
    Geometry g;
    g.width = scene.box.width;
    g.sides = scene.box.sides;
    if (scene.box.roughFloor) {
        const int n = std::max(1, static_cast<int>(std::lround(g.width / scene.box.floorSpacing)));
        g.floorRadius = 0.5 * scene.box.floorD;
        for (int k = 0; k < n; ++k) g.floorDisks.push_back({(k + 0.5) * g.width / n, g.floorRadius});
    }
    return g;
}

double meanSquareDiameter(const Scene& scene) {
    const Sizes& s = scene.sizes;
    switch (s.kind) {
        case SizeKind::Equal: return scene.d * scene.d;
        case SizeKind::Species: {
            double m = 0;
            for (const SpeciesSpec& k : s.species) m += k.fraction * k.d * k.d;
            return m;
        }
        case SizeKind::Uniform:
        case SizeKind::Gaussian: return scene.d * scene.d * (1.0 + s.dispersity * s.dispersity);
    }
    return scene.d * scene.d;
}

Body bodyOf(const Scene& scene, double diameter) {
    if (scene.sizes.kind == SizeKind::Equal) return Body::homogeneous(1.0, 0.5 * scene.d);
    return Body::homogeneous(diameter * diameter / meanSquareDiameter(scene), 0.5 * diameter);
}

namespace {

// An index in [0, n), from one uniform draw (portable: no library distribution).
int uniformIndex(RandomStream& rng, int n) { return std::min(n - 1, static_cast<int>(rng.uniform() * n)); }

// Counts per species that sum to n: floor(f n) each, then one more for the
// largest remainders (ties to the earlier species).
std::vector<int> speciesCounts(const std::vector<SpeciesSpec>& species, int n) {
    std::vector<int> count;
    std::vector<std::pair<double, int>> remainder;
    int left = n;
    for (std::size_t k = 0; k < species.size(); ++k) {
        const double exact = species[k].fraction * n;
        count.push_back(static_cast<int>(std::floor(exact)));
        left -= count.back();
        remainder.push_back({exact - count.back(), static_cast<int>(k)});
    }
    std::stable_sort(remainder.begin(), remainder.end(), [](auto a, auto b) { return a.first > b.first; });
    for (int k = 0; k < left; ++k) ++count[remainder[k % remainder.size()].second];
    return count;
}

// The standard deviation of a unit normal truncated to [-2, 2].
double truncatedNormalSd() {
    const double c = 2.0, phi = std::exp(-0.5 * c * c) / std::sqrt(2.0 * std::numbers::pi);
    return std::sqrt(1.0 - 2.0 * c * phi / std::erf(c / std::numbers::sqrt2));
}

}  // namespace

double largestDiameter(const Scene& scene) {
    const Sizes& s = scene.sizes;
    switch (s.kind) {
        case SizeKind::Equal: return scene.d;
        case SizeKind::Species: {
            double m = 0;
            for (const SpeciesSpec& k : s.species) m = std::max(m, k.d);
            return m;
        }
        case SizeKind::Uniform: return scene.d * (1.0 + std::sqrt(3.0) * s.dispersity);
        case SizeKind::Gaussian: return scene.d * (1.0 + 2.0 * s.dispersity / truncatedNormalSd());
    }
    return scene.d;
}

double smallestDiameter(const Scene& scene) {
    const Sizes& s = scene.sizes;
    if (s.kind == SizeKind::Species) {
        double m = s.species.front().d;
        for (const SpeciesSpec& k : s.species) m = std::min(m, k.d);
        return m;
    }
    return 2.0 * scene.d - largestDiameter(scene);  // equal disks, and the continuous ones, symmetric about d
}

DrawnSizes drawSizes(const Scene& scene, std::uint64_t seed) {
    const Sizes& s = scene.sizes;
    const auto n = static_cast<std::size_t>(scene.N);
    DrawnSizes out{std::vector<double>(n, scene.d), std::vector<int>(n, 0)};
    if (s.kind == SizeKind::Equal) return out;
    RandomStream rng(seed, StreamPurpose::Sizes, 0);
    if (s.kind == SizeKind::Species) {
        const std::vector<int> count = speciesCounts(s.species, scene.N);
        out.species.clear();
        for (std::size_t k = 0; k < count.size(); ++k) out.species.insert(out.species.end(), count[k], static_cast<int>(k));
        for (int i = scene.N - 1; i > 0; --i) std::swap(out.species[i], out.species[uniformIndex(rng, i + 1)]);
        for (std::size_t i = 0; i < n; ++i) out.diameter[i] = s.species[out.species[i]].d;
        return out;
    }
    if (s.kind == SizeKind::Uniform) {
        const double halfWidth = std::sqrt(3.0) * s.dispersity;
        for (double& d : out.diameter) d = scene.d * (1.0 + halfWidth * (2.0 * rng.uniform() - 1.0));
        return out;
    }
    const double sigma = scene.d * s.dispersity / truncatedNormalSd();
    for (double& d : out.diameter) {
        double z;
        do z = rng.normal(); while (std::fabs(z) > 2.0);
        d = scene.d + sigma * z;
    }
    return out;
}

std::unique_ptr<TapProtocol> tapProtocolOf(const Scene& scene) { return std::make_unique<DilationKick>(scene); }

}  // namespace tapsim
