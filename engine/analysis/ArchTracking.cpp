#include "ArchTracking.h"

#include <algorithm>

namespace tapsim {

namespace {
// The arch with the largest (shared disks, size), compared in that order
// (ties: the lower arch number); -1 without arches.
int bestArch(const ArchMembers& members, const std::set<int>& previous) {
    std::map<int, std::pair<int, int>> score;  // arch -> (shared, size)
    for (const auto& [disk, m] : members) {
        auto& s = score[m.arch];
        s.first += previous.count(disk) ? 1 : 0;
        s.second += 1;
    }
    int best = -1;
    std::pair<int, int> bestScore{0, 0};
    for (const auto& [arch, s] : score)
        if (s > bestScore) {
            best = arch;
            bestScore = s;
        }
    return best;
}
}  // namespace

std::set<int> archDisks(const ArchMembers& members, int arch) {
    std::set<int> disks;
    for (const auto& [disk, m] : members)
        if (m.arch == arch) disks.insert(disk);
    return disks;
}

std::vector<std::set<int>> followArch(const std::vector<ArchMembers>& snapshots) {
    std::vector<std::set<int>> followed(snapshots.size());
    for (std::size_t k = 0; k < snapshots.size(); ++k) {
        // at the first snapshot nothing is shared: the largest arch
        const int arch = bestArch(snapshots[k], k > 0 ? followed[k - 1] : std::set<int>{});
        if (arch >= 0) followed[k] = archDisks(snapshots[k], arch);
    }
    return followed;
}

ArchPersistence archPersistence(const ArchMembers& before, const ArchMembers& after) {
    std::map<int, std::set<int>> a, b;  // arch -> disks
    for (const auto& [disk, m] : before) a[m.arch].insert(disk);
    for (const auto& [disk, m] : after) b[m.arch].insert(disk);
    ArchPersistence p;
    for (const auto& [arch, disks] : a) {
        std::map<int, int> shared;  // arch of `after` -> disks shared with this one
        for (int disk : disks)
            if (const auto it = after.find(disk); it != after.end()) ++shared[it->second.arch];
        double best = 0;
        for (const auto& [other, n] : shared) {
            const double j = static_cast<double>(n) / static_cast<double>(disks.size() + b[other].size() - n);
            best = std::max(best, j);
        }
        ++p.arches;
        p.survived += best >= 0.5 ? 1 : 0;
        p.overlapSum += best;
    }
    return p;
}

std::vector<std::pair<int, int>> mutuallyStablePairs(const ArchMembers& members, const std::set<int>& disks) {
    const auto supports = [&](int i, int j) {
        const ArchMember& m = members.at(i);
        return m.left == j || m.right == j;
    };
    std::vector<std::pair<int, int>> pairs;
    for (int i : disks)
        for (int j : disks)
            if (i < j && supports(i, j) && supports(j, i)) pairs.emplace_back(i, j);
    return pairs;
}

}  // namespace tapsim
