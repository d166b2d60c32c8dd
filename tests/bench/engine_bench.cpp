// Engine benchmark (not a test): the standard scene, N = 1000, 20 taps after
// the zero tap, for grains A at xi = 3 % and grains B at xi = 0.1 %, under
// model 3's stopping rules and model 2's. Prints events per tap, events per
// second and the median CPU seconds per tap.
#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "Cli.h"
#include "Random.h"
#include "TapCycle.h"

using namespace tapsim;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void bench(const char* name, const Grains& grains, double xi, int taps, ZenoRule zeno) {
    Scene s;
    s.grains = grains;
    s.stopping.zeno = zeno;
    s.intensity = {{0, xi}};
    DiskSet disks;
    const auto seed = runSeed(1, 0);
    settleFromInsertion(disks, s, seed);
    std::vector<double> seconds, events;
    double totalEvents = 0, totalSeconds = 0, outright = 0, collisions = 0;
    for (int t = 0; t <= taps; ++t) {
        const double start = processCpuSeconds();
        const SettleStats st = applyTap(disks, s, seed, t);
        const double sec = processCpuSeconds() - start;
        if (t == 0) continue;  // the zero tap starts from the loose settled packing
        seconds.push_back(sec);
        events.push_back(static_cast<double>(st.events));
        totalEvents += static_cast<double>(st.events);
        collisions += static_cast<double>(st.collisions());
        totalSeconds += sec;
        outright += st.stoppedOutright + st.netStopped;
    }
    std::printf("%-34s events/tap %8.0f (median)  collisions/tap %8.0f  %5.2f M events/s  "
                "median %6.1f ms/tap  stopped outright %.3f %%\n",
                name, median(events), collisions / taps, totalEvents / totalSeconds / 1e6,
                1e3 * median(seconds), 100.0 * outright / (taps * s.N));
}
}  // namespace

int main() {
    std::printf("engine benchmark: N = 1000, 20 taps after the zero tap, one core\n");
    for (const auto& [rule, zeno] : {std::pair{"model 3", ZenoRule::Study}, std::pair{"model 2", ZenoRule::Model2}}) {
        bench((std::string("grains A, xi = 3 %, ") + rule).c_str(), Grains{0.6, 0.4, 0.5, 0.02}, 0.03, 20, zeno);
        bench((std::string("grains B, xi = 0.1 %, ") + rule).c_str(), Grains{0.9, 0.2, 0.5, 0.02}, 0.001, 20, zeno);
    }
    return 0;
}
