// tap: appends taps to a run file, resuming from its last complete tap.
#include <algorithm>
#include <iostream>

#include "Cli.h"
#include "Errors.h"
#include "ModelVersion.h"
#include "RunDriver.h"
#include "RunFile.h"

namespace {
const char* kAbout = R"(Appends taps to a run made by `settle`, from its last complete tap up to
tap T (default: the scene's "taps"). Each tap (dilation, random kick,
re-settling) is written in one transaction, so a `tap` killed at any moment
and started again continues from the last complete tap, and the finished run
is identical to one that was never interrupted: the random stream of tap t
depends only on the run's seed and t. An analysis made in the run file
(`analyse RUN.db`) describes the taps it held: the first new tap deletes it,
and `tap` says so.

On a terminal it shows progress (taps done, events per second, time left);
otherwise it is silent but for errors.

Before it continues, it checks the stored state (N disks, finite, inside
the box, no overlaps, at the last tap of the taps table; data/README.md).
)";

const char* kExit = R"(Exit status: 0 done (also when there was nothing left to do); 2 bad input
(not a run file, a damaged one, a run made by another model version) or
another process adding taps to the same run (this one then stops and writes
nothing); 1 a tap did not come to rest within the event budget, or the disk
is full or failing (nothing of that tap is written; run tap again later).
)";
}  // namespace

int main(int argc, char** argv) {
    return tapsim::runMain("tap", [&] {
        CLI::App app{kAbout, "tap"};
        app.footer(kExit);
        std::string path;
        int until = -1;
        app.add_option("RUN.db", path, "the run file")->type_name("")->required();
        tapsim::addInteger(app, "--until", until, 0, 10'000'000, "last tap to make (default: the scene's taps)")
            ->type_name("T");
        tapsim::parseOptions(app, argc, argv);
        tapsim::RunFile file(path);
        const auto& scene = file.scene();
        if (until < 0) until = scene.taps;
        if (!file.archiveRecord().empty())
            throw tapsim::InputError(file.path() + ": is an archive entry (positions only at the taps figures "
                                     "draw), not a run to continue; `make runs` re-simulates it");
        if (until > scene.taps)
            throw tapsim::InputError("option --until: " + std::to_string(until) + " is beyond the scene's " +
                                     std::to_string(scene.taps) + " taps (its \"taps\"); give T <= " +
                                     std::to_string(scene.taps));
        const int last = file.lastTap();
        if (last < 0) throw tapsim::InputError(file.path() + ": holds no zero tap; re-create it with settle");
        if (until <= last)
            std::cerr << "tap: " << file.path() << " holds taps up to " << last << " already; nothing to do\n";
        else if (!file.analysisTables().empty())
            std::cerr << "tap: " << file.path() << " holds an analysis of taps 0.." << last
                      << ", which tapping on deletes (with the first new tap): analyse the run again\n";
        tapsim::DiskSet disks = file.stateDisks();
        tapsim::TapProgress progress(last + 1, until);
        for (int t = last + 1; t <= until; ++t) {
            const auto record = tapsim::runTap(disks, scene, file.seed(), t);
            file.appendTap(record, disks);
            progress.done(record);
        }
        return 0;
    });
}
