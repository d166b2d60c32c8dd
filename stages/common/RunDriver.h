// Running taps for the stages `settle` and `tap`: one tap, timed, checked.
#pragma once

#include <cstdint>

#include "RunFile.h"
#include "Scene.h"
#include "Settler.h"

namespace tapsim {

// Tap `tap` of the run (-1: settling from insertion, from rest). Fills the
// record and leaves the static packing in `disks`. Throws std::runtime_error
// (exit status 1) naming the tap and the budget if settling did not come to rest.
TapRecord runTap(DiskSet& disks, const Scene& scene, std::uint64_t seed, int tap);

// One line per tap on a terminal ("tap 17/200, 1.6 M events/s, 0:12 left"),
// overwritten in place; silent when standard error is not a terminal.
class TapProgress {
public:
    TapProgress(int firstTap, int lastTap);
    void done(const TapRecord& record);
    ~TapProgress();

private:
    bool show_;
    int first_, last_;
    double cpu_ = 0;
    std::int64_t events_ = 0;
};

}  // namespace tapsim
