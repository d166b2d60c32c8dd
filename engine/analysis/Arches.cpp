#include "Arches.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tapsim {

namespace {
// The best candidate so far on one side of a disk: the lowest n_y, then the
// lowest rank (floor < left wall < right wall < disks by index).
struct Best {
    int who = kNoSupport;
    double ny = 2.0;
    static int rank(int who) { return who == kFloor ? -3 : who == kLeftWall ? -2 : who == kRightWall ? -1 : who; }
    void offer(int candidate, double candidateNy) {
        if (candidateNy < ny || (candidateNy == ny && rank(candidate) < rank(who))) {
            who = candidate;
            ny = candidateNy;
        }
    }
};

struct SideChoice {
    Best left, right;
    void offer(int candidate, Vec2 n, double maxNy) {
        if (n.y > maxNy) return;  // above the friction cone's reach
        if (n.x <= 0) left.offer(candidate, n.y);
        if (n.x >= 0) right.offer(candidate, n.y);
    }
};

int findRoot(std::vector<int>& parent, int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}
}  // namespace

ArchAnalysis findArches(const Packing& packing, const std::vector<NeighbourPair>& pairs, const ArchRule& rule) {
    const int n = packing.size();
    const Geometry& g = packing.geometry;
    const double maxNy = std::sin(std::atan(rule.friction));
    std::vector<SideChoice> choice(n);
    for (int i = 0; i < n; ++i) {
        const Vec2 p = packing.position[i];
        const double r = packing.radius(i), gap = (rule.contactCutoff - 1) * (2 * r);
        if (p.y - r < gap) choice[i].offer(kFloor, {0, -1}, maxNy);
        if (!g.periodic()) {
            if (p.x - r < gap) choice[i].offer(kLeftWall, {-1, 0}, maxNy);
            if (g.width - p.x - r < gap) choice[i].offer(kRightWall, {1, 0}, maxNy);
        }
        for (const Vec2 f : g.floorDisks) {
            const Vec2 s = g.separation(f, p);
            const double distance = norm(s);
            if (distance < rule.contactCutoff * (r + g.floorRadius)) choice[i].offer(kFloor, (1.0 / distance) * s, maxNy);
        }
    }
    for (const auto& pr : pairs) {
        if (pr.distance >= rule.contactCutoff * (packing.radius(pr.i) + packing.radius(pr.j))) continue;
        const Vec2 u = (1.0 / pr.distance) * pr.bond;
        choice[pr.i].offer(pr.j, u, maxNy);
        choice[pr.j].offer(pr.i, -u, maxNy);
    }
    ArchAnalysis a;
    a.supports.resize(n);
    for (int i = 0; i < n; ++i) {
        a.supports[i] = {choice[i].left.who, choice[i].right.who};
        a.unsupported += a.supports[i].supported() ? 0 : 1;
    }
    std::vector<int> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    std::vector<bool> inArch(n, false);
    for (int i = 0; i < n; ++i) {
        const Supports& s = a.supports[i];
        if (!s.supported()) continue;
        for (int j : {s.left, s.right}) {
            if (j <= i || !a.supports[j].supported() || !a.supports[j].has(i)) continue;  // each pair once
            parent[findRoot(parent, i)] = findRoot(parent, j);
            inArch[i] = inArch[j] = true;
        }
    }
    a.archOf.assign(n, -1);
    std::vector<int> archOfRoot(n, -1);
    for (int i = 0; i < n; ++i) {  // ascending i: arches ordered by their first disk, members sorted
        if (!inArch[i]) continue;
        int& k = archOfRoot[findRoot(parent, i)];
        if (k < 0) {
            k = static_cast<int>(a.arches.size());
            a.arches.emplace_back();
        }
        a.arches[k].push_back(i);
        a.archOf[i] = k;
    }
    return a;
}

}  // namespace tapsim
