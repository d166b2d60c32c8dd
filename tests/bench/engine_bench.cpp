// Engine benchmark (not a test). For each workload: the standard scene
// (N = 1000 in a box 1 x 0.5 filled at random), settled from rest, then
// `--taps` taps after the zero tap; prints events and collisions per tap,
// events and collisions per second and the median CPU milliseconds per tap,
// one line per workload in the format the side-by-side comparison reads
// (tests/bench/side_by_side.sh). `--scaling` runs grains A at 3 % for N = 250
// ... 8000 in boxes scaled to keep the aspect.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "Cli.h"
#include "Errors.h"
#include "ModelVersion.h"
#include "Random.h"
#include "TapCycle.h"

using namespace tapsim;

namespace {

const char* kAbout = "engine_bench: events per second and CPU time per tap of the engine.\n";

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Every event of the process, settlings from rest and zero taps included
// (for instruction counts per event under a profiler).
double gAllEvents = 0, gAllCollisions = 0;

void count(const SettleStats& st) {
    gAllEvents += static_cast<double>(st.events);
    gAllCollisions += static_cast<double>(st.collisions());
}

void bench(const std::string& name, const Scene& s, int taps, const Numerics& numerics) {
    DiskSet disks;
    const auto seed = runSeed(1, 0);
    count(settleFromInsertion(disks, s, seed, numerics));
    std::vector<double> seconds, events;
    double totalEvents = 0, totalSeconds = 0, outright = 0, collisions = 0;
    for (int t = 0; t <= taps; ++t) {
        const double start = processCpuSeconds();
        const SettleStats st = applyTap(disks, s, seed, t, numerics);
        const double sec = processCpuSeconds() - start;
        count(st);
        if (t == 0) continue;  // the zero tap starts from the loose settled packing
        seconds.push_back(sec);
        events.push_back(static_cast<double>(st.events));
        totalEvents += static_cast<double>(st.events);
        collisions += static_cast<double>(st.collisions());
        totalSeconds += sec;
        outright += st.stoppedOutright + st.netStopped;
    }
    std::printf("%-34s events/tap %8.0f (median)  collisions/tap %8.0f  %5.2f M events/s  "
                "median %6.1f ms/tap  stopped outright %.3f %%  %5.2f M collisions/s\n",
                name.c_str(), median(events), collisions / taps, totalEvents / totalSeconds / 1e6,
                1e3 * median(seconds), 100.0 * outright / (taps * s.N), collisions / totalSeconds / 1e6);
    std::fflush(stdout);
}

Scene workload(const Grains& grains, double xi) {
    Scene s;
    s.grains = grains;
    s.intensity = {{0, xi}};
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    return runMain("engine_bench", [&] {
        CLI::App app{kAbout, "engine_bench"};
        bool scaling = false;
        int taps = 20;
        std::string which = "all";
        Numerics numerics;
        const auto* tapsOption = addInteger(app, "--taps", taps, 1, 100000,
                                            "taps after the zero tap per workload (default 20; 5 with --scaling)");
        app.add_option("--workload", which, "a3: grains A at xi = 3 %; b01: grains B at xi = 0.1 %; all (default)")
            ->type_name("W");
        addNumber(app, "--shell", numerics.shell, 0.01, 4.0, "the neighbourhood side, in diameters (default: the engine's)")
            ->type_name("S");
        app.add_flag("--scaling", scaling,
                     "grains A at 3 % for N = 250, 500, 1000, 2000, 4000, 8000\n"
                     "(5 taps each unless --taps), box and fill height scaled by sqrt(N/1000)");
        parseOptions(app, argc, argv);
        if (scaling && tapsOption->count() == 0) taps = 5;
        if (which != "all" && which != "a3" && which != "b01")
            throw InputError("--workload: expected a3, b01 or all, got \"" + which + "\"");
        const Grains a{0.6, 0.4, 0.5, 0.02}, b{0.9, 0.2, 0.5, 0.02};
        std::string model = std::string(", ") + (kModelVersion + 7);  // "tapsim-model-4" -> ", model 4"
        std::replace(model.begin(), model.end(), '-', ' ');
        std::printf("engine benchmark: %s, shell %.3g d, %d taps after the zero tap, one core\n", kModelVersion,
                    numerics.shell, taps);
        if (scaling) {
            for (int n : {250, 500, 1000, 2000, 4000, 8000}) {
                Scene s = workload(a, 0.03);
                const double scale = std::sqrt(n / 1000.0);
                s.N = n;
                s.box.width *= scale;
                s.fillHeight *= scale;
                bench("grains A, xi = 3 %, N = " + std::to_string(n), s, taps, numerics);
            }
            return 0;
        }
        if (which != "b01") bench("grains A, xi = 3 %" + model, workload(a, 0.03), taps, numerics);
        if (which != "a3") bench("grains B, xi = 0.1 %" + model, workload(b, 0.001), taps, numerics);
        std::printf("all settlings of this process: %.0f events, %.0f collisions\n", gAllEvents, gAllCollisions);
        return 0;
    });
}
