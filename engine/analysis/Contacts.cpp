#include "Contacts.h"

#include <algorithm>
#include <numeric>

#include "Errors.h"

namespace tapsim {

std::vector<NeighbourPair> neighbourPairs(const std::vector<Vec2>& positions, double maxDistance) {
    const int n = static_cast<int>(positions.size());
    std::vector<int> byX(n);
    std::iota(byX.begin(), byX.end(), 0);
    std::sort(byX.begin(), byX.end(), [&](int a, int b) {
        return positions[a].x < positions[b].x || (positions[a].x == positions[b].x && a < b);
    });
    std::vector<NeighbourPair> pairs;
    const double max2 = maxDistance * maxDistance;
    for (int a = 0; a < n; ++a) {
        const Vec2 p = positions[byX[a]];
        for (int b = a + 1; b < n && positions[byX[b]].x - p.x < maxDistance; ++b) {
            const double r2 = norm2(positions[byX[b]] - p);
            if (r2 >= max2) continue;
            const int i = std::min(byX[a], byX[b]), j = std::max(byX[a], byX[b]);
            pairs.push_back({i, j, std::sqrt(r2)});
        }
    }
    std::sort(pairs.begin(), pairs.end(),
              [](const NeighbourPair& x, const NeighbourPair& y) { return x.i < y.i || (x.i == y.i && x.j < y.j); });
    return pairs;
}

ContactStatistics contactStatistics(const std::vector<Vec2>& positions, double d, const Rect& window,
                                    const std::vector<NeighbourPair>& pairs, double cutoff) {
    std::vector<int> contacts(positions.size(), 0);
    for (const auto& pr : pairs) {
        if (pr.distance >= cutoff * d) continue;
        ++contacts[pr.i];
        ++contacts[pr.j];
    }
    ContactStatistics s;
    s.cutoff = cutoff;
    std::array<int, 7> count{};
    long total = 0;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        if (!window.contains(positions[i])) continue;
        if (contacts[i] > 6)
            throw InputError("disk " + std::to_string(i) + " has " + std::to_string(contacts[i]) +
                             " contacts within " + std::to_string(cutoff) + " d: the disks overlap");
        ++count[contacts[i]];
        total += contacts[i];
        ++s.bulkDisks;
    }
    if (s.bulkDisks == 0) throw InputError("the bulk window holds no disk centre");
    s.meanCoordination = static_cast<double>(total) / s.bulkDisks;
    for (int p = 0; p <= 6; ++p) s.fraction[p] = static_cast<double>(count[p]) / s.bulkDisks;
    return s;
}

}  // namespace tapsim
