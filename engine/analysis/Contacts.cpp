#include "Contacts.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "Errors.h"

namespace tapsim {

std::vector<NeighbourPair> neighbourPairs(const Packing& packing, double reach) {
    const int n = packing.size();
    const auto& x = packing.position;
    const Geometry& g = packing.geometry;
    double rMax = 0;
    for (int i = 0; i < n; ++i) rMax = std::max(rMax, packing.radius(i));
    const double reachX = reach * (2 * rMax);  // no pair farther apart in x is closer than reach (r_i + r_j)
    std::vector<int> byX(n);
    std::iota(byX.begin(), byX.end(), 0);
    std::sort(byX.begin(), byX.end(), [&](int a, int b) { return x[a].x < x[b].x || (x[a].x == x[b].x && a < b); });
    std::vector<NeighbourPair> pairs;
    const auto consider = [&](int a, int b) {
        const int i = std::min(a, b), j = std::max(a, b);
        const Vec2 bond = g.separation(x[j], x[i]);
        const double r2 = norm2(bond), limit = reach * (packing.radius(i) + packing.radius(j));
        if (r2 < limit * limit) pairs.push_back({i, j, std::sqrt(r2), bond});
    };
    for (int a = 0; a < n; ++a) {
        const double xa = x[byX[a]].x;
        for (int b = a + 1; b < n && x[byX[b]].x - xa < reachX; ++b) consider(byX[a], byX[b]);
        if (g.periodic())  // across the seam: the disks at the start of the period, shifted by one period
            for (int b = 0; b < a && x[byX[b]].x + g.width - xa < reachX; ++b) consider(byX[a], byX[b]);
    }
    const auto byIndex = [](const NeighbourPair& p, const NeighbourPair& q) {
        return p.i < q.i || (p.i == q.i && p.j < q.j);
    };
    std::sort(pairs.begin(), pairs.end(), byIndex);
    // In a period narrower than 2 reachX a pair is met both ways round: keep it once.
    pairs.erase(std::unique(pairs.begin(), pairs.end(),
                            [](const NeighbourPair& p, const NeighbourPair& q) { return p.i == q.i && p.j == q.j; }),
                pairs.end());
    return pairs;
}

int contactBound(const Packing& packing) {
    double rMin = packing.rMin, rMax = packing.rMax;
    if (rMin == 0) {
        if (packing.size() == 0) return 6;
        rMin = rMax = packing.radius(0);
        for (int i = 1; i < packing.size(); ++i) {
            rMin = std::min(rMin, packing.radius(i));
            rMax = std::max(rMax, packing.radius(i));
        }
    }
    return static_cast<int>(std::floor(std::numbers::pi / std::asin(rMin / (kMaxContactCutoff * (rMax + rMin)))));
}

ContactStatistics contactStatistics(const Packing& packing, const Rect& window,
                                    const std::vector<NeighbourPair>& pairs, double cutoff) {
    std::vector<int> contacts(packing.position.size(), 0);
    for (const auto& pr : pairs) {
        if (pr.distance >= cutoff * (packing.radius(pr.i) + packing.radius(pr.j))) continue;
        ++contacts[pr.i];
        ++contacts[pr.j];
    }
    const int bound = contactBound(packing);
    ContactStatistics s;
    s.cutoff = cutoff;
    std::vector<int> count(bound + 1, 0);
    long total = 0;
    for (std::size_t i = 0; i < packing.position.size(); ++i) {
        if (!window.contains(packing.position[i])) continue;
        if (contacts[i] > bound)
            throw InputError("disk " + std::to_string(i) + " has " + std::to_string(contacts[i]) +
                             " contacts within " + std::to_string(cutoff) + " (r_i + r_j), more than " +
                             std::to_string(bound) + " disks fit around it: the disks overlap");
        ++count[contacts[i]];
        total += contacts[i];
        ++s.bulkDisks;
    }
    if (s.bulkDisks == 0) throw InputError("the bulk window holds no disk centre");
    s.meanCoordination = static_cast<double>(total) / s.bulkDisks;
    for (int p = 0; p <= bound; ++p) s.fraction.push_back(static_cast<double>(count[p]) / s.bulkDisks);
    return s;
}

}  // namespace tapsim
