#include "Order.h"

#include <cmath>

namespace tapsim {

std::vector<std::complex<double>> sixfoldOrder(const Packing& packing, const std::vector<NeighbourPair>& pairs,
                                               double cutoff) {
    const std::size_t n = packing.position.size();
    std::vector<std::complex<double>> sum(n, 0.0);
    std::vector<int> neighbours(n, 0);
    for (const auto& p : pairs) {
        if (!(p.distance < cutoff * (packing.radius(p.i) + packing.radius(p.j)))) continue;
        const Vec2 b = p.bond;
        // exp(6 i theta) of the bond i -> j as the sixth power of its unit vector (no trigonometry,
        // only correctly rounded operations); the bond j -> i differs by pi, which 6 theta does not see.
        const std::complex<double> z = std::complex<double>(b.x, b.y) / std::sqrt(b.x * b.x + b.y * b.y);
        const std::complex<double> z3 = z * z * z, e = z3 * z3;
        sum[p.i] += e;
        sum[p.j] += e;
        ++neighbours[p.i];
        ++neighbours[p.j];
    }
    for (std::size_t k = 0; k < n; ++k)
        if (neighbours[k] > 0) sum[k] /= static_cast<double>(neighbours[k]);
    return sum;
}

OrderStatistics orderStatistics(const Packing& packing, const Rect& window, const std::vector<NeighbourPair>& pairs,
                                const OrderRule& rule) {
    const auto psi = sixfoldOrder(packing, pairs, rule.cutoff);
    std::array<std::complex<double>, 3> mean{};
    OrderStatistics out;
    for (std::size_t k = 0; k < packing.position.size(); ++k) {
        const Vec2 p = packing.position[k];
        int region = -1;
        if (p.y < window.yLo)
            region = 0;
        else if (p.y < window.yHi)
            region = window.contains(p) ? 2 : 1;
        if (region < 0) continue;
        RegionOrder& r = out.regions[region];
        const double m = std::abs(psi[k]);
        ++r.disks;
        r.meanPsi6 += m;
        if (m >= rule.orderedFrom) r.orderedFraction += 1;
        mean[region] += psi[k];
    }
    for (int k = 0; k < 3; ++k) {
        RegionOrder& r = out.regions[k];
        const double n = r.disks;
        r.meanPsi6 = r.disks > 0 ? r.meanPsi6 / n : std::nan("");
        r.orderedFraction = r.disks > 0 ? r.orderedFraction / n : std::nan("");
        r.globalPsi6 = r.disks > 0 ? std::abs(mean[k]) / n : std::nan("");
    }
    return out;
}

}  // namespace tapsim
