#include "Analysis.h"

#include <algorithm>
#include <numbers>

#include "Delaunay.h"
#include "Errors.h"

namespace tapsim {

PackingAnalysis analysePacking(const Packing& packing, const AnalysisSettings& settings, double friction) {
    PackingAnalysis a;
    const bool contacts = settings.wants("contacts"), arches = settings.wants("arches"),
               order = settings.wants("order");
    if (settings.wants("rho") || contacts || settings.wants("pores") || order) {
        a.window = bulkWindow(packing, settings.window);
        const Rect& w = a.window.rect;
        if (!(w.xHi > w.xLo && w.yHi > w.yLo))
            throw InputError("analysis.window: the bulk window is empty (free surface at " +
                             std::to_string(a.window.surfaceHeight / packing.d) +
                             " d; the margins leave nothing): lower the margins or use a deeper packing");
        a.rho = packingFraction(packing, w);
        if (a.rho->disksInWindow == 0) throw InputError("analysis.window: the bulk window holds no disk centre");
        if (!settings.wants("rho")) a.rho.reset();
    }
    if (contacts || arches || order) {
        const double reach = std::max({contacts ? settings.contactCutoffs.back() : 0.0,
                                       arches ? settings.archContactCutoff : 0.0, order ? settings.order.cutoff : 0.0});
        const auto pairs = neighbourPairs(packing, reach);
        if (contacts)
            for (double c : settings.contactCutoffs)
                a.contacts.push_back(contactStatistics(packing, a.window.rect, pairs, c));
        if (arches) a.arches = findArches(packing, pairs, {settings.archContactCutoff, friction});
        if (order) a.order = orderStatistics(packing, a.window.rect, pairs, settings.order);
    }
    if (settings.wants("pores")) {
        PoreStatistics p;
        const auto triangles = delaunayTriangles(packing);
        p.triangles = static_cast<int>(triangles.size());
        const auto bulk = bulkFreeVolumes(packing, a.window.rect, triangles);
        const double diskArea = std::numbers::pi * packing.d * packing.d / 4;
        p.bulkTriangles = static_cast<int>(bulk.v.size());
        p.bulkArea = bulk.area;
        for (double x : bulk.v) {
            p.histogram.add(x);
            p.poreArea += x * diskArea;
        }
        p.tail = exponentialTail(bulk.v, settings.tailFrom, settings.tailMinCount);
        a.pores = p;
    }
    return a;
}

}  // namespace tapsim
