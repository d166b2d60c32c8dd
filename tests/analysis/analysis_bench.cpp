// Analysis benchmark (not a test): every observable of one settled packing
// of the standard scene (N = 1000, grains A, zero tap at xi = 3 %). Prints
// the median ms per packing of each step and of analysePacking as a whole.
#include <algorithm>
#include <cstdio>
#include <functional>
#include <vector>

#include "Analysis.h"
#include "Delaunay.h"
#include "Cli.h"
#include "SettledPacking.h"

using namespace tapsim;

namespace {

// Median CPU milliseconds of `repeats` calls.
double medianMs(const std::function<void()>& f, int repeats = 200) {
    std::vector<double> ms;
    for (int k = 0; k < repeats; ++k) {
        const double start = processCpuSeconds();
        f();
        ms.push_back(1e3 * (processCpuSeconds() - start));
    }
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
}
}  // namespace

int main() {
    const Scene& scene = standardScene();
    const auto& p = settledPacking();
    const double mu = scene.grains.mu;
    AnalysisSettings all = readAnalysisSettings(nlohmann::json::object(), "defaults");
    auto only = [&](const char* name) {
        AnalysisSettings s = all;
        s.observables = {name};
        return s;
    };
    const auto rho = only("rho"), contacts = only("contacts"), pores = only("pores"), arches = only("arches");
    volatile double sink = 0;
    std::printf("analysis benchmark: one settled packing, N = %d, median CPU ms per packing\n", scene.N);
    std::printf("  rho (window, exact areas)      %7.3f ms\n",
                medianMs([&] { sink = sink + analysePacking(p, rho, mu).rho->rho; }));
    std::printf("  contacts (3 cutoffs)           %7.3f ms\n",
                medianMs([&] { sink = sink + analysePacking(p, contacts, mu).contacts[0].meanCoordination; }));
    std::printf("  Delaunay triangulation alone   %7.3f ms\n",
                medianMs([&] { sink = sink + static_cast<double>(delaunayTriangles(p).size()); }));
    std::printf("  pores (triangulation, v, fit)  %7.3f ms\n",
                medianMs([&] { sink = sink + analysePacking(p, pores, mu).pores->bulkArea; }));
    std::printf("  arches                         %7.3f ms\n",
                medianMs([&] { sink = sink + static_cast<double>(analysePacking(p, arches, mu).arches->unsupported); }));
    std::printf("  all observables                %7.3f ms   (goal: under 5 ms)\n",
                medianMs([&] { sink = sink + analysePacking(p, all, mu).rho->rho; }));
    return 0;
}
