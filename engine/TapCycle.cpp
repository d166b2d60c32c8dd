#include "TapCycle.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "Errors.h"

namespace tapsim {

DiskSet randomInsertion(const Scene& scene, std::uint64_t seed, RandomStream& rng) {
    const Geometry box = geometryOf(scene);
    const DrawnSizes sizes = drawSizes(scene, seed);
    const double dMax = *std::max_element(sizes.diameter.begin(), sizes.diameter.end());
    const double width = box.width, height = scene.fillHeight, floor = box.floorTop();
    const int nx = std::max(1, static_cast<int>(width / dMax)), ny = std::max(1, static_cast<int>(height / dMax));
    const double cx = width / nx, cy = height / ny;  // cells of side >= the largest diameter
    // Cell lists: the first disk of each cell and the next one of each disk
    // (4 bytes per cell: engine/store/SceneFile.cpp bounds the cells, data/README.md).
    std::vector<int> head(static_cast<std::size_t>(nx) * ny, -1), next;
    std::vector<Vec2> placed;
    placed.reserve(scene.N);
    next.reserve(scene.N);
    // The columns around column ix, each once (wrapping round between periodic sides).
    std::vector<int> columns;
    auto columnsAround = [&](int ix) {
        columns.clear();
        if (!box.periodic() || nx < 3) {
            for (int x = std::max(ix - 1, 0); x <= std::min(ix + 1, nx - 1); ++x) columns.push_back(x);
        } else {
            for (int x = ix - 1; x <= ix + 1; ++x) columns.push_back((x + nx) % nx);
        }
    };
    const std::int64_t maxAttempts = 10'000LL * scene.N;
    std::int64_t attempts = 0;
    while (static_cast<int>(placed.size()) < scene.N) {
        if (++attempts > maxAttempts)
            throw InputError("random insertion placed only " + std::to_string(placed.size()) + " of " +
                             std::to_string(scene.N) + " disks in " + std::to_string(maxAttempts) +
                             " attempts: lower N or raise box.fill_height");
        const std::size_t k = placed.size();
        const double r = 0.5 * sizes.diameter[k];
        Vec2 p;
        if (box.periodic()) p.x = box.wrap(rng.uniform(0.0, width));
        else p.x = rng.uniform(r, width - r);
        p.y = rng.uniform(floor + r, height - r);
        const int ix = std::min(nx - 1, static_cast<int>(p.x / cx));
        const int iy = std::min(ny - 1, static_cast<int>(p.y / cy));
        columnsAround(ix);
        bool free = true;
        for (int y = std::max(iy - 1, 0); free && y <= std::min(iy + 1, ny - 1); ++y)
            for (int x : columns) {
                for (int j = head[static_cast<std::size_t>(y) * nx + x]; j >= 0; j = next[j]) {
                    const double sigma = r + 0.5 * sizes.diameter[j];
                    if (norm2(box.separation(p, placed[j])) < sigma * sigma) { free = false; break; }
                }
                if (!free) break;
            }
        if (!free) continue;
        int& first = head[static_cast<std::size_t>(iy) * nx + ix];
        next.push_back(first);
        first = static_cast<int>(k);
        placed.push_back(p);
    }
    // In rows of the largest diameter, each left to right: disks near in
    // space are near in memory (the engine's arrays are indexed by disk),
    // which keeps large N in the caches. A pure function of the positions.
    std::vector<int> order(placed.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::sort(order.begin(), order.end(), [&](int i, int j) {
        const Vec2 a = placed[i], b = placed[j];
        const double ra = std::floor(a.y / dMax), rb = std::floor(b.y / dMax);
        return ra != rb ? ra < rb : a.x != b.x ? a.x < b.x : a.y < b.y;
    });
    std::vector<Vec2> position;
    std::vector<Body> body;
    std::vector<int> species;
    for (int i : order) {
        position.push_back(placed[i]);
        body.push_back(bodyOf(scene, sizes.diameter[i]));
        species.push_back(sizes.species[i]);
    }
    return DiskSet(std::move(position), std::move(body), std::move(species));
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

void DilationKick::shake(DiskSet& disks, int tap, RandomStream& rng) const {
    const double xi = scene_.xiAt(tap);
    const double meanHeight = centreOfMassHeight(disks.position);
    dilate(disks, xi);
    randomKick(disks, xi, meanHeight, scene_.kick, rng);
}

double centreOfMassHeight(const std::vector<Vec2>& positions) {
    double s = 0;
    for (const auto& p : positions) s += p.y;
    return positions.empty() ? 0.0 : s / static_cast<double>(positions.size());
}

SettleStats settleFromInsertion(DiskSet& disks, const Scene& scene, std::uint64_t seed,
                                const Numerics& numerics) {
    RandomStream rng(seed, StreamPurpose::Insertion, 0);
    disks = randomInsertion(scene, seed, rng);
    return settleUntilAtRest(disks, geometryOf(scene), scene.grains, scene.stopping, numerics);
}

SettleStats applyTap(DiskSet& disks, const Scene& scene, std::uint64_t seed, int tap,
                     const Numerics& numerics) {
    RandomStream rng(seed, StreamPurpose::Kick, static_cast<std::uint64_t>(tap));
    tapProtocolOf(scene)->shake(disks, tap, rng);
    return settleUntilAtRest(disks, geometryOf(scene), scene.grains, scene.stopping, numerics);
}

}  // namespace tapsim
