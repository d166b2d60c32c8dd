// analyse: per-tap observables of a run, written into its run file or into
// an analysis file of their own (--out).
#include <filesystem>
#include <iostream>

#include "AnalysisSettings.h"
#include "AnalysisStore.h"
#include "AtomicFile.h"
#include "Cli.h"
#include "Errors.h"
#include "JsonReader.h"
#include "RunFile.h"
#include "SceneFile.h"

namespace {
const char* kAbout = R"help(Computes observables of a run and stores them in the run file as tables
analysis_* (columns and units: data/README.md, "Observables (analyse)"):

  rho       packing fraction in the bulk window (exact disk areas), the
            window, the free surface, the disks in the window
  mobility  mu(t) = -(com_height(t+1) - com_height(t)) / d for every tap
  contacts  <N_c> and N_c^(p), p = 0..6 (more in a size mixture), of the bulk
            disks, per cutoff
  pores     Delaunay free volumes of the bulk triangles: histogram, v0_pore
  arches    supports, mutually stable disks, arches and their members
  order     six-fold bond order psi6 below, beside and inside the window

Position-based observables are computed at the taps whose positions the run
keeps. Each invocation replaces exactly the tables of the observables it
computes, in one transaction: the file holds either the old or the new
tables. The same run and settings give identical tables (see --digest).

With --out the run file is only read: the tables go to a new analysis file
OUT.db (written whole, then renamed), which names its run in table
analysed_run (the run's file name and results digest; `archive pack
--analysis` checks them). The pipeline analyses this way, one file per run
and analysis settings, so that scenes analysing the same runs differently
(data/budget) never overwrite each other's tables.
)help";

const char* kExit = R"(Exit status: 0 done; 2 bad input (the message names the file, key or option;
also a damaged run file: kept positions that are not a packing, heights that
are not numbers), and then the run file is left as it was.
)";
}  // namespace

int main(int argc, char** argv) {
    return tapsim::runMain("analyse", [&] {
        CLI::App app{kAbout, "analyse"};
        app.footer(kExit);
        std::string runPath, scenePath, observables;
        bool digest = false;
        app.add_option("RUN.db", runPath, "the run file")->type_name("")->required();
        auto* sceneOption = app.add_option("--scene", scenePath,
                                           "the scene whose \"analysis\" object gives the settings\n"
                                           "(defaults without it); its simulation part must be the\n"
                                           "run's stored scene")
                                ->type_name("FILE");
        auto* observablesOption = app.add_option("--observables", observables,
                                                 "comma-separated, overrides the scene's list\n"
                                                 "(default: rho,mobility,contacts,pores,arches,order)")
                                      ->type_name("LIST");
        std::string outPath;
        auto* outOption = app.add_option("--out", outPath, "write the tables to this new analysis file, not into RUN.db")
                              ->type_name("OUT.db");
        app.add_flag("--digest", digest, "print the SHA-256 of the analysis tables of RUN.db and exit")
            ->excludes(sceneOption)
            ->excludes(observablesOption)
            ->excludes(outOption);
        tapsim::parseOptions(app, argc, argv);
        if (sceneOption->count() > 0) tapsim::checkGiven("--scene", scenePath, "the path of a scene file");
        const bool toFile = outOption->count() > 0;  // else into RUN.db
        if (toFile) tapsim::checkOutput("--out", outPath, {runPath, scenePath});
        const tapsim::RunFile run(runPath);
        if (!run.archiveRecord().empty())
            throw tapsim::InputError(runPath + ": is an archive entry, already analysed, with positions only at "
                                     "the taps figures draw; `make analyses` re-simulates and analyses it");
        if (digest) {
            std::cout << tapsim::analysisDigest(runPath) << "\n";
            return 0;
        }
        tapsim::AnalysisSettings settings = tapsim::readAnalysisSettings(nlohmann::json::object(), "defaults");
        if (sceneOption->count() > 0) {
            const tapsim::SceneFile scene = tapsim::readScene(scenePath);
            if (tapsim::canonicalSimulation(scene) != tapsim::canonicalSimulation(run.scene()))
                throw tapsim::InputError("option --scene: " + scenePath + " is not the scene of " + runPath +
                                         " (its simulation keys differ from the stored scene; see runinfo)");
            settings = tapsim::readAnalysisSettings(scene.analysis, scenePath);
        }
        if (observablesOption->count() > 0)
            settings.observables = tapsim::parseObservableList(observables, "option --observables");

        const tapsim::Scene& scene = run.scene();
        std::vector<tapsim::TapAnalysis> taps;
        if (settings.needsPositions()) {
            const auto kept = run.keptTaps();
            if (kept.empty())
                throw tapsim::InputError(runPath + ": keeps no positions (snapshots), which every observable but "
                                         "mobility needs; the scene's keep_positions decides which taps are kept");
            for (int tap : kept) {
                const tapsim::Packing packing = run.packing(run.snapshot(tap));
                try {
                    taps.push_back({tap, tapsim::analysePacking(packing, settings, scene.grains.mu)});
                } catch (const tapsim::InputError& e) {
                    throw tapsim::InputError(runPath + ": tap " + std::to_string(tap) + ": " + e.what());
                }
            }
        }
        std::vector<tapsim::MobilityRow> mobility;
        if (settings.wants("mobility")) {
            mobility = tapsim::mobilitySeries(tapsim::readComHeights(runPath, scene.d), scene.d);
            if (mobility.empty())
                throw tapsim::InputError(runPath + ": mobility needs two consecutive taps t >= 0; the run has " +
                                         std::to_string(run.lastTap() + 1) + " (append taps with `tap`)");
        }
        if (!toFile) {
            tapsim::writeAnalysisTables(runPath, settings, taps, mobility, scene.N);
            return 0;
        }
        tapsim::writeThroughTemporary(outPath, [&](const std::string& tmp) {
            tapsim::createAnalysisFile(tmp, std::filesystem::path(runPath).filename().string(), run.resultsDigest());
            tapsim::writeAnalysisTables(tmp, settings, taps, mobility, scene.N);
        });
        return 0;
    });
}
