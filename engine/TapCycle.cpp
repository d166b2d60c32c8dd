#include "TapCycle.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "Errors.h"

namespace tapsim {

std::vector<Vec2> randomInsertion(const Scene& scene, RandomStream& rng) {
    const double d = scene.d, half = 0.5 * d;
    const double width = scene.box.width, height = scene.fillHeight;
    const int nx = std::max(1, static_cast<int>(width / d)), ny = std::max(1, static_cast<int>(height / d));
    const double cx = width / nx, cy = height / ny;  // cells of side >= d
    // Cell lists: the first disk of each cell and the next one of each disk
    // (4 bytes per cell: engine/store/SceneFile.cpp bounds the cells, data/README.md).
    std::vector<int> head(static_cast<std::size_t>(nx) * ny, -1), next;
    std::vector<Vec2> placed;
    placed.reserve(scene.N);
    next.reserve(scene.N);
    const std::int64_t maxAttempts = 10'000LL * scene.N;
    std::int64_t attempts = 0;
    while (static_cast<int>(placed.size()) < scene.N) {
        if (++attempts > maxAttempts)
            throw InputError("random insertion placed only " + std::to_string(placed.size()) + " of " +
                             std::to_string(scene.N) + " disks in " + std::to_string(maxAttempts) +
                             " attempts: lower N or raise box.fill_height");
        const Vec2 p{rng.uniform(half, width - half), rng.uniform(half, height - half)};
        const int ix = std::min(nx - 1, static_cast<int>(p.x / cx));
        const int iy = std::min(ny - 1, static_cast<int>(p.y / cy));
        bool free = true;
        for (int y = std::max(iy - 1, 0); free && y <= std::min(iy + 1, ny - 1); ++y)
            for (int x = std::max(ix - 1, 0); free && x <= std::min(ix + 1, nx - 1); ++x)
                for (int j = head[static_cast<std::size_t>(y) * nx + x]; j >= 0; j = next[j])
                    if (norm2(p - placed[j]) < d * d) { free = false; break; }
        if (!free) continue;
        int& first = head[static_cast<std::size_t>(iy) * nx + ix];
        next.push_back(first);
        first = static_cast<int>(placed.size());
        placed.push_back(p);
    }
    // In rows of height d, each left to right: disks near in space are near
    // in memory (the engine's arrays are indexed by disk), which keeps large
    // N in the caches. A pure function of the positions.
    std::sort(placed.begin(), placed.end(), [d](Vec2 a, Vec2 b) {
        const double ra = std::floor(a.y / d), rb = std::floor(b.y / d);
        return ra != rb ? ra < rb : a.x != b.x ? a.x < b.x : a.y < b.y;
    });
    return placed;
}

void dilate(DiskSet& disks, double xi) {
    for (auto& p : disks.position) p.y *= 1.0 + xi;
}

void randomKick(DiskSet& disks, double xi, double meanHeight, KickDistribution kick, RandomStream& rng) {
    const Dynamics dyn;
    Vec2 momentum{};
    double mass = 0;
    for (int i = 0; i < disks.size(); ++i) {
        const Body& b = disks.body[i];
        const double dEp = dyn.potential(b.mass, xi * meanHeight);
        const double vT = std::sqrt(2.0 * dEp / b.mass), wT = std::sqrt(2.0 * dEp / b.inertia);
        if (kick == KickDistribution::Uniform) {
            disks.velocity[i].x = rng.uniform(-2.0 * vT, 2.0 * vT);
            disks.velocity[i].y = rng.uniform(-2.0 * vT, 2.0 * vT);
            disks.spin[i] = rng.uniform(-2.0 * wT, 2.0 * wT);
        } else {  // the same variance: (4 v_T)^2 / 12
            const double sd = 2.0 / std::sqrt(3.0);
            disks.velocity[i].x = sd * vT * rng.normal();
            disks.velocity[i].y = sd * vT * rng.normal();
            disks.spin[i] = sd * wT * rng.normal();
        }
        momentum += b.mass * disks.velocity[i];
        mass += b.mass;
    }
    const Vec2 mean = (1.0 / mass) * momentum;
    for (auto& v : disks.velocity) v -= mean;
}

double centreOfMassHeight(const std::vector<Vec2>& positions) {
    double s = 0;
    for (const auto& p : positions) s += p.y;
    return positions.empty() ? 0.0 : s / static_cast<double>(positions.size());
}

SettleStats settleFromInsertion(DiskSet& disks, const Scene& scene, std::uint64_t seed,
                                const Numerics& numerics) {
    RandomStream rng(seed, StreamPurpose::Insertion, 0);
    disks = DiskSet(randomInsertion(scene, rng), scene.d);
    return settleUntilAtRest(disks, scene.box, scene.grains, scene.stopping, numerics);
}

SettleStats applyTap(DiskSet& disks, const Scene& scene, std::uint64_t seed, int tap,
                     const Numerics& numerics) {
    const double xi = scene.xiAt(tap);
    const double meanHeight = centreOfMassHeight(disks.position);
    dilate(disks, xi);
    RandomStream rng(seed, StreamPurpose::Kick, static_cast<std::uint64_t>(tap));
    randomKick(disks, xi, meanHeight, scene.kick, rng);
    return settleUntilAtRest(disks, scene.box, scene.grains, scene.stopping, numerics);
}

}  // namespace tapsim
