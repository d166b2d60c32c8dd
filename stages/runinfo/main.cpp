// runinfo: what a run file holds; its results digest; a snapshot as JSON.
#include <charconv>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "AtomicFile.h"
#include "Cli.h"
#include "Errors.h"
#include "RunFile.h"
#include "RunName.h"

namespace {
const char* kHelp = R"(usage: runinfo RUN.db [--digest | --name | --export TAP [--out FILE]]

Without options: a summary of the run (scene, run index, seed, model version,
taps done, taps whose positions are kept) and how its disks came to rest:
per tap (mean over taps 1 to the last) the events, and the disks each
stopping path stopped or touched (data/README.md, "Run file").

  --digest       print the SHA-256 of the run's results (every table but the
                 timings): equal digests mean byte-identical results
  --name         print the name the pipeline gives this run file (stages/plan):
                 the hash of its model version, scene and run index
  --export TAP   write the positions kept at TAP as a JSON document
                 (format "tapsim-packing/1", see data/README.md) to
                 standard output or to --out FILE (written then renamed)

Exit status: 0 done; 2 bad input (not a run file, a damaged one, tap not
kept, positions that are not a packing: nothing is exported then).
)";

// Shortest text that reads back as the same double.
std::string exact(double x) {
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

std::string packingJson(const tapsim::RunFile& file, int tap) {
    const auto positions = file.snapshot(tap);
    const auto& sc = file.scene();
    std::ostringstream s;
    s << "{\n  \"format\": \"tapsim-packing/1\",\n"
      << "  \"units\": \"L = m = g = 1 (container width, disk mass, gravity)\",\n"
      << "  \"box\": {\"floor\": 0, \"left\": 0, \"right\": " << exact(sc.box.width) << ", \"top\": \"open\"},\n"
      << "  \"d\": " << exact(sc.d) << ",\n  \"N\": " << positions.size() << ",\n  \"tap\": " << tap << ",\n"
      << "  \"run_index\": " << file.runIndex() << ",\n  \"seed\": " << file.seed() << ",\n"
      << "  \"model_version\": \"" << file.modelVersion() << "\",\n"
      << "  \"static\": true,\n  \"positions\": [";
    for (std::size_t i = 0; i < positions.size(); ++i)
        s << (i ? ",\n    " : "\n    ") << "[" << exact(positions[i].x) << ", " << exact(positions[i].y) << "]";
    s << "\n  ]\n}\n";
    return s.str();
}
}  // namespace

int main(int argc, char** argv) {
    return tapsim::runMain("runinfo", [&] {
        tapsim::CommandLine cl(argc, argv, kHelp, {"digest", "name"});
        if (cl.positional().size() != 1) throw tapsim::InputError("expected one run file (see --help)");
        const bool digest = cl.flag("digest"), name = cl.flag("name");
        const auto exportTap = cl.option("export");
        const auto out = cl.option("out");
        cl.finish();
        if (int(digest) + int(name) + int(exportTap.has_value()) > 1)
            throw tapsim::InputError("options --digest, --name and --export: one at a time");
        if (out && !exportTap) throw tapsim::InputError("option --out: only with --export TAP");
        tapsim::RunFile file(cl.positional()[0]);
        if (digest) {
            std::cout << file.resultsDigest() << "\n";
            return 0;
        }
        if (name) {
            std::cout << tapsim::runName(file.scene(), file.runIndex()) << "\n";
            return 0;
        }
        if (exportTap) {
            const int tap = static_cast<int>(tapsim::parseInteger(*exportTap, "option --export", -1, 1 << 30));
            const std::string json = packingJson(file, tap);
            if (out) tapsim::writeFileAtomically(*out, json); else std::cout << json;
            return 0;
        }
        const auto kept = file.keptTaps();
        std::cout << "run file      " << file.path() << "\n"
                  << "run index     " << file.runIndex() << " (seed " << file.seed() << ")\n"
                  << "model version " << file.modelVersion() << "\n"
                  << "last tap      " << file.lastTap() << " of " << file.scene().taps << "\n"
                  << "kept taps     " << kept.size();
        for (std::size_t i = 0; i < kept.size() && i < 20; ++i) std::cout << (i ? ", " : ": ") << kept[i];
        std::cout << (kept.size() > 20 ? ", ..." : "") << "\n";
        const auto paths = file.stoppingPaths();
        if (!paths.empty()) std::cout << "per tap (mean over taps 1.." << file.lastTap() << ")\n";
        for (const auto& [what, mean] : paths) std::printf("  %-24s %12.1f\n", what.c_str(), mean);
        return 0;
    });
}
