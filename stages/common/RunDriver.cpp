#include "RunDriver.h"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "Cli.h"
#include "Errors.h"
#include "ModelVersion.h"
#include "TapCycle.h"

namespace tapsim {

TapRecord runTap(DiskSet& disks, const Scene& scene, std::uint64_t seed, int tap) {
    if (const std::string why = notSimulated(scene.model); !why.empty())
        throw InputError("this scene is not simulated here: " + why);
    const double start = processCpuSeconds();
    TapRecord r;
    r.tap = tap;
    r.xi = tap < 0 ? 0.0 : scene.xiAt(tap);
    Frames* frames = nullptr;
    if (tap == scene.framesTap) {
        r.frames.every = scene.framesEvery;
        frames = &r.frames;
    }
    r.stats = tap < 0 ? settleFromInsertion(disks, scene, seed, {}, frames) : applyTap(disks, scene, seed, tap, {}, frames);
    r.cpuSeconds = processCpuSeconds() - start;
    r.comHeight = centreOfMassHeight(disks.position);
    if (!r.stats.atRest) {
        throw std::runtime_error(
            (tap < 0 ? std::string("settling from rest") : "tap " + std::to_string(tap)) +
            " did not come to rest within stopping.event_budget = " + std::to_string(scene.stopping.eventBudget) +
            " events (" + std::to_string(r.stats.stillMoving) + " disks still moving); nothing was written. "
            "Grains that never lose energy (eps0 = 1 with smooth disks) cannot come to rest; "
            "otherwise raise stopping.event_budget");
    }
    return r;
}

TapProgress::TapProgress(int firstTap, int lastTap)
    : show_(stderrIsTerminal()), first_(firstTap), last_(lastTap) {}

void TapProgress::done(const TapRecord& r) {
    cpu_ += r.cpuSeconds;
    events_ += r.stats.events;
    if (!show_) return;
    const int done = r.tap - first_ + 1, total = last_ - first_ + 1;
    const double left = cpu_ / done * (total - done);
    std::fprintf(stderr, "\rtap %d/%d  %.2f M events/s  %.0f ms/tap  %d:%02d left   ", r.tap, last_,
                 static_cast<double>(events_) / cpu_ / 1e6, 1e3 * cpu_ / done, static_cast<int>(left) / 60,
                 static_cast<int>(left) % 60);
    std::fflush(stderr);
}

TapProgress::~TapProgress() {
    if (show_ && events_ > 0) std::fprintf(stderr, "\n");
}

}  // namespace tapsim
