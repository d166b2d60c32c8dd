// runinfo: what a run file holds; its results digest; a snapshot as JSON.
#include <charconv>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "AtomicFile.h"
#include "Cli.h"
#include "Errors.h"
#include "RunFile.h"
#include "RunName.h"
#include "System.h"

namespace {
const char* kAbout = R"(Without options: a summary of the run (scene, run index, seed, model version,
taps done, taps whose positions are kept) and how its disks came to rest:
per tap (mean over taps 1 to the last) the events, and the disks each
stopping path stopped or touched (data/README.md, "Run file").
)";

const char* kExit = R"(Exit status: 0 done; 2 bad input (not a run file, a damaged one, tap not
kept, positions that are not a packing: nothing is exported then).
)";

// Shortest text that reads back as the same double.
std::string exact(double x) {
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

// Format 1 for equal disks between walls on a flat floor (the study's
// system); format 2 adds what else the run has: periodic sides, a rough
// floor's fixed disks, each disk's radius and species.
std::string packingJson(const tapsim::RunFile& file, int tap) {
    const tapsim::Packing p = file.packing(file.snapshot(tap));
    const auto& sc = file.scene();
    const tapsim::Geometry& g = p.geometry;
    const bool mixture = sc.sizes.kind != tapsim::SizeKind::Equal, study = !mixture && !g.periodic() && !g.rough();
    auto list = [](auto&& values) {
        std::string s;
        for (const auto& v : values) s += (s.empty() ? "" : ", ") + v;
        return "[" + s + "]";
    };
    std::ostringstream s;
    s << "{\n  \"format\": \"tapsim-packing/" << (study ? 1 : 2) << "\",\n"
      << "  \"units\": \"L = m = g = 1 (container width, disk mass, gravity)\",\n";
    if (g.periodic()) s << "  \"box\": {\"floor\": 0, \"sides\": \"periodic\", \"period\": " << exact(g.width);
    else s << "  \"box\": {\"floor\": 0, \"left\": 0, \"right\": " << exact(g.width);
    s << ", \"top\": \"open\"";
    if (g.rough()) {
        std::vector<std::string> x;
        for (const auto& f : g.floorDisks) x.push_back(exact(f.x));
        s << ",\n          \"floor_disks\": {\"d\": " << exact(2 * g.floorRadius) << ", \"y\": "
          << exact(g.floorDisks.front().y) << ", \"x\": " << list(x) << "}";
    }
    s << "},\n  \"d\": " << exact(sc.d) << ",\n  \"N\": " << p.size() << ",\n  \"tap\": " << tap << ",\n"
      << "  \"run_index\": " << file.runIndex() << ",\n  \"seed\": " << file.seed() << ",\n"
      << "  \"model_version\": \"" << file.modelVersion() << "\",\n";
    if (mixture) {
        std::vector<std::string> r, k;
        for (int i = 0; i < p.size(); ++i) r.push_back(exact(p.radius(i))), k.push_back(std::to_string(p.species[i]));
        s << "  \"radius\": " << list(r) << ",\n  \"species\": " << list(k) << ",\n";
    }
    s << "  \"static\": true,\n  \"positions\": [";
    for (int i = 0; i < p.size(); ++i)
        s << (i ? ",\n    " : "\n    ") << "[" << exact(p.position[i].x) << ", " << exact(p.position[i].y) << "]";
    s << "\n  ]\n}\n";
    return s.str();
}
// The disks kept at `tap` as gnuplot rows "x y radius species" (L), the
// rough floor's fixed disks last with species -1.
std::string packingTsv(const tapsim::RunFile& file, int tap) {
    const tapsim::Packing p = file.packing(file.snapshot(tap));
    std::ostringstream s;
    s << "# tap " << tap << " of " << file.path() << ": x y radius species (L; species -1: the floor's fixed disks)\n";
    for (int i = 0; i < p.size(); ++i)
        s << exact(p.position[i].x) << '\t' << exact(p.position[i].y) << '\t' << exact(p.radius(i)) << '\t'
          << p.species[i] << '\n';
    for (const auto& f : p.geometry.floorDisks)
        s << exact(f.x) << '\t' << exact(f.y) << '\t' << exact(p.geometry.floorRadius) << "\t-1\n";
    return s.str();
}
// The frames of the scene's frames tap as gnuplot index blocks, one a frame,
// each headed "# frame K at t = T" and holding packingTsv's rows with the
// frame's time t as a fifth column (the last frame: the pile at rest).
std::string framesTsv(const tapsim::RunFile& file) {
    const tapsim::Frames f = file.frames();
    if (f.time.empty())
        throw tapsim::InputError(file.path() + ": holds no frames (the scene's key \"frames\" asks for them)");
    std::ostringstream s;
    for (std::size_t k = 0; k < f.time.size(); ++k) {
        const tapsim::Packing p = file.packing(f.positions[k]);
        s << (k ? "\n\n" : "") << "# frame " << k << " at t = " << exact(f.time[k]) << " sqrt(L/g) of tap "
          << file.scene().framesTap << ": x y radius species (L) t (sqrt(L/g))\n";
        const std::string t = exact(f.time[k]);
        for (int i = 0; i < p.size(); ++i)
            s << exact(p.position[i].x) << '\t' << exact(p.position[i].y) << '\t' << exact(p.radius(i)) << '\t'
              << p.species[i] << '\t' << t << '\n';
        for (const auto& d : p.geometry.floorDisks)
            s << exact(d.x) << '\t' << exact(d.y) << '\t' << exact(p.geometry.floorRadius) << "\t-1\t" << t << '\n';
    }
    return s.str();
}
}  // namespace

int main(int argc, char** argv) {
    return tapsim::runMain("runinfo", [&] {
        CLI::App app{kAbout, "runinfo"};
        app.footer(kExit);
        std::string path;
        bool digest = false, name = false;
        int exportTap = 0;
        std::string out;
        app.add_option("RUN.db", path, "the run file")->type_name("")->required();
        app.add_flag("--digest", digest,
                     "print the SHA-256 of the run's results (every table but the\n"
                     "timings): equal digests mean byte-identical results");
        app.add_flag("--name", name,
                     "print the name the pipeline gives this run file (stages/plan):\n"
                     "the hash of its model version, scene and run index");
        const auto* exporting = tapsim::addInteger(app, "--export", exportTap, -1, 1 << 30,
                                                   "write the positions kept at TAP as a JSON document\n"
                                                   "(format \"tapsim-packing/1\", see data/README.md) to\n"
                                                   "standard output or to --out FILE (written then renamed)")
                                    ->type_name("TAP");
        bool tsv = false, frames = false;
        app.add_flag("--frames", frames, "write the frames of the scene's frames tap (key \"frames\":\n"
                                         "the disks every span of simulated time, from the kick to rest)\n"
                                         "as gnuplot blocks of rows \"x y radius species t\", to --out FILE");
        app.add_flag("--tsv", tsv, "with --export: rows \"x y radius species\" for gnuplot instead\n"
                                   "of JSON (the rough floor's fixed disks last, species -1)");
        const auto* outOption = app.add_option("--out", out, "with --export or --frames: the file to write")->type_name("FILE");
        tapsim::parseOptions(app, argc, argv);
        const bool exports = exporting->count() > 0;
        if (int(digest) + int(name) + int(exports) > 1)
            throw tapsim::InputError("options --digest, --name and --export: one at a time");
        if (tsv && !exports) throw tapsim::InputError("option --tsv: only with --export TAP");
        if (frames && (digest || name || exports))
            throw tapsim::InputError("option --frames: not with --digest, --name or --export");
        if (frames && outOption->count() == 0) throw tapsim::InputError("option --frames: needs --out FILE");
        if (outOption->count() > 0 && !exports && !frames)
            throw tapsim::InputError("option --out: only with --export TAP or --frames");
        if (outOption->count() > 0) tapsim::checkOutput("--out", out, {path});
        tapsim::RunFile file(path);
        if (frames) {
            tapsim::writeFileAtomically(out, framesTsv(file));
            return 0;
        }
        if (!file.archiveRecord().empty() && !exports)
            throw tapsim::InputError(path + ": is an archive entry (a run reduced to what the figures keep), not a "
                                     "run file; `archive scene` gives its scene, --export TAP the positions it keeps");
        if (digest) {
            std::cout << file.resultsDigest() << "\n";
            return 0;
        }
        if (name) {
            std::cout << tapsim::runName(file.scene(), file.runIndex()) << "\n";
            return 0;
        }
        if (exports) {
            const std::string text = tsv ? packingTsv(file, exportTap) : packingJson(file, exportTap);
            if (outOption->count() > 0) tapsim::writeFileAtomically(out, text); else std::cout << text;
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
