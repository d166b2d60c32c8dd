// settle: creates a run file: random insertion, settling from rest, zero tap.
#include <cstdio>
#include <iostream>

#include "Cli.h"
#include "Errors.h"
#include "Random.h"
#include "RunDriver.h"
#include "RunFile.h"
#include "SceneFile.h"

namespace {
const char* kAbout = R"(Creates one run of a scene: N disks inserted at random into the insertion
box, settled from rest, then the zero tap (t = 0) at the scene's intensity.
The run file holds the scene, the run index and seed, the model version, the
statistics of the settling (tap -1) and of the zero tap, and positions where
the scene keeps them. It is written under RUN.db.tmp and renamed when
complete: RUN.db either exists whole or not at all. Append taps with `tap`.
)";

const char* kExit = R"(Exit status: 0 done; 2 bad input (the message names the file and key, also
for a scene too large for memory: data/README.md) or another settle creating
the same run; 1 the packing did not come to rest within the event budget, or
the disk is full or failing (then neither RUN.db nor RUN.db.tmp is left).
)";
}  // namespace

int main(int argc, char** argv) {
    return tapsim::runMain("settle", [&] {
        CLI::App app{kAbout, "settle"};
        app.footer(kExit);
        std::string scenePath, out;
        std::int64_t runIndex = -1;
        app.add_option("--scene", scenePath, "scene JSON (keys and units: data/README.md)")->type_name("FILE")->required();
        tapsim::addInteger(app, "--run", runIndex, 0, 1'000'000,
                           "run index, 0 .. runs-1 of the scene; the run's seed is a\n"
                           "pure function of the scene's seed and R")
            ->type_name("R")
            ->required();
        app.add_option("--out", out, "the run file to create (must not exist)")->type_name("FILE")->required();
        tapsim::parseOptions(app, argc, argv);
        tapsim::checkGiven("--scene", scenePath, "the path of a scene file");
        tapsim::checkOutput("--out", out, {scenePath});
        const tapsim::SceneFile scene = tapsim::readScene(scenePath);
        if (runIndex < 0 || runIndex >= scene.runs)
            throw tapsim::InputError("option --run: expected a run index in [0, " + std::to_string(scene.runs - 1) +
                                     "] (the scene's \"runs\"), got " + std::to_string(runIndex));
        const std::uint64_t seed = tapsim::runSeed(scene.seed, static_cast<std::uint64_t>(runIndex));
        auto file = tapsim::RunFile::create(out, scene, static_cast<int>(runIndex), seed);
        try {
            tapsim::DiskSet disks;
            tapsim::TapProgress progress(-1, 0);
            for (int tap : {-1, 0}) {
                const auto record = tapsim::runTap(disks, scene, seed, tap);
                file.appendTap(record, disks);
                progress.done(record);
            }
            file.publish();
        } catch (...) {
            std::remove((out + ".tmp").c_str());
            throw;
        }
        return 0;
    });
}
