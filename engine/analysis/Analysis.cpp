#include "Analysis.h"

#include <algorithm>
#include <numbers>

#include "Delaunay.h"
#include "Errors.h"

namespace tapsim {

PackingAnalysis analysePacking(const std::vector<Vec2>& positions, const Box& box, const AnalysisSettings& settings) {
    PackingAnalysis a;
    const bool contacts = settings.wants("contacts"), arches = settings.wants("arches"),
               order = settings.wants("order");
    if (settings.wants("rho") || contacts || settings.wants("pores") || order) {
        a.window = bulkWindow(positions, box.d, box.width, settings.window);
        const Rect& w = a.window.rect;
        if (!(w.xHi > w.xLo && w.yHi > w.yLo))
            throw InputError("analysis.window: the bulk window is empty (free surface at " +
                             std::to_string(a.window.surfaceHeight / box.d) +
                             " d; the margins leave nothing): lower the margins or use a deeper packing");
        a.rho = packingFraction(positions, box.d, w);
        if (a.rho->disksInWindow == 0) throw InputError("analysis.window: the bulk window holds no disk centre");
        if (!settings.wants("rho")) a.rho.reset();
    }
    if (contacts || arches || order) {
        const double reach = std::max({contacts ? settings.contactCutoffs.back() : 0.0,
                                       arches ? settings.archContactCutoff : 0.0, order ? settings.order.cutoff : 0.0});
        const auto pairs = neighbourPairs(positions, reach * box.d);
        if (contacts)
            for (double c : settings.contactCutoffs)
                a.contacts.push_back(contactStatistics(positions, box.d, a.window.rect, pairs, c));
        if (arches)
            a.arches = findArches(positions, box.d, box.width, pairs, {settings.archContactCutoff, box.friction});
        if (order) a.order = orderStatistics(positions, box.d, a.window.rect, pairs, settings.order);
    }
    if (settings.wants("pores")) {
        PoreStatistics p;
        const auto triangles = delaunayTriangles(positions);
        p.triangles = static_cast<int>(triangles.size());
        const auto v = bulkFreeVolumes(positions, box.d, a.window.rect, triangles);
        const double diskArea = std::numbers::pi * box.d * box.d / 4;
        p.bulkTriangles = static_cast<int>(v.size());
        for (double x : v) {
            p.histogram.add(x);
            p.bulkArea += (x + 0.5) * diskArea;
            p.poreArea += x * diskArea;
        }
        p.tail = exponentialTail(v, settings.tailFrom, settings.tailMinCount);
        a.pores = p;
    }
    return a;
}

}  // namespace tapsim
