// archtrack: the data of Fig. 6, one arch followed from snapshot to snapshot.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "AnalysisStore.h"
#include "ArchTracking.h"
#include "AtomicFile.h"
#include "Cli.h"
#include "Errors.h"
#include "RunFile.h"

namespace {
const char* kAbout = R"(Follows one arch through the kept snapshots T1, T2, ... of an analysed run
(tables snapshots and analysis_arch_members): at T1 the largest arch; at each
later tap the arch that shares most disks with the one followed before (ties:
the larger; the rule: engine/analysis/ArchTracking.h). The window is a square
of side 14 d centred on the arch at T1 (with periodic sides every disk is
drawn at its image nearest to the centre).
FILE.tsv holds, per tap k, four gnuplot index blocks (units L):
  4k    the disks in the window: x y radius in_followed_arch(1/0) in_an_arch(1/0)
  4k+1  segments joining mutually stable disks of every arch: x y dx dy
  4k+2  the followed arch's segments at the previous snapshot (NaN at T1)
  4k+3  ... at the next snapshot (NaN at the last)
With --persistence, for RUN.db ... (each analysed for arches at the taps
T1, T2, ...): how the arches of each tap live on at the next one (the rule:
ArchTracking.h, archPersistence), one row per run and pair of taps:
  run  tap  xi_percent  arches  survived  overlap_sum
(the intensity of tap T_k+1, the arches at T_k, those matched at T_k+1 with
a Jaccard overlap >= 1/2, and the sum of their best overlaps).
)";

const char* kExit = "Exit status: 0 done; 2 bad input (tap not kept or not analysed for arches).\n";

// Segments joining the mutually stable pairs of the given disks of snapshot
// `of` (ArchTracking.h), at the positions `at`, each placed by `place`.
template <typename Place>
void segments(std::ostringstream& out, const tapsim::ArchMembers& of, const std::set<int>& disks,
              const tapsim::Packing& at, Place place) {
    const auto pairs = tapsim::mutuallyStablePairs(of, disks);
    for (const auto& [i, j] : pairs) {
        const tapsim::Vec2 a = place(at.position[i]), ab = at.geometry.separation(at.position[j], at.position[i]);
        out << a.x << "\t" << a.y << "\t" << ab.x << "\t" << ab.y << "\n";
    }
    if (pairs.empty()) out << "NaN\tNaN\tNaN\tNaN\n";  // keeps the block, so gnuplot's index counts it
}
// The persistence rows of the runs at the taps (kAbout).
std::string persistenceTsv(const std::vector<std::string>& paths, const std::vector<int>& taps) {
    std::ostringstream tsv;
    tsv.precision(10);
    tsv << "run\ttap\txi_percent\tarches\tsurvived\toverlap_sum\n";
    for (const auto& path : paths) {
        const tapsim::RunFile file(path);
        std::vector<tapsim::ArchMembers> members;
        for (const int tap : taps) members.push_back(tapsim::readArchMembers(path, tap, file.scene().N));
        for (std::size_t k = 0; k + 1 < taps.size(); ++k) {
            const auto p = tapsim::archPersistence(members[k], members[k + 1]);
            tsv << file.runIndex() << "\t" << taps[k] << "\t" << 100 * file.scene().xiAt(taps[k + 1]) << "\t"
                << p.arches << "\t" << p.survived << "\t" << p.overlapSum << "\n";
        }
    }
    return tsv.str();
}
}  // namespace

int main(int argc, char** argv) {
    return tapsim::runMain("archtrack", [&] {
        CLI::App app{kAbout, "archtrack"};
        app.footer(kExit);
        std::string tapList, out;
        std::vector<std::string> paths;
        bool persistence = false;
        app.add_option("--taps", tapList, "the kept snapshots to follow the arch through, in order")
            ->type_name("T1,T2,...")
            ->required();
        app.add_option("--out", out, "the TSV file to write")->type_name("FILE.tsv")->required();
        app.add_flag("--persistence", persistence, "how the arches live on from tap to tap, over RUN.db ... (above)");
        app.add_option("RUN.db", paths, "the analysed run file (with --persistence: one or more)")
            ->type_name("")
            ->required();
        tapsim::parseOptions(app, argc, argv);
        tapsim::checkOutput("--out", out, paths);
        if (!persistence && paths.size() > 1)
            throw tapsim::InputError("archtrack: one run file follows an arch; several only with --persistence");
        std::vector<int> taps;
        for (const auto& t : tapsim::splitList(tapList, "option --taps")) {
            taps.push_back(static_cast<int>(tapsim::parseInteger(t, "option --taps", -1, 1 << 30)));
            if (taps.size() > 1 && taps.back() <= taps[taps.size() - 2])
                throw tapsim::InputError("option --taps: expected increasing taps, got " + std::to_string(taps.back()) +
                                         " after " + std::to_string(taps[taps.size() - 2]));
        }
        if (persistence) {
            tapsim::writeFileAtomically(out, persistenceTsv(paths, taps));
            return 0;
        }
        const std::string& path = paths.front();
        const tapsim::RunFile file(path);
        const auto tables = file.analysisTables();
        if (std::find(tables.begin(), tables.end(), "analysis_arch_members") == tables.end())
            throw tapsim::InputError(path + ": no table analysis_arch_members (analyse it with arches)");
        const tapsim::Scene& scene = file.scene();
        std::vector<tapsim::Packing> packings;
        std::vector<tapsim::ArchMembers> members;
        for (const int tap : taps) {
            packings.push_back(file.packing(file.snapshot(tap)));
            members.push_back(tapsim::readArchMembers(path, tap, packings.back().size()));
        }
        const tapsim::Geometry& geometry = packings[0].geometry;
        const auto followed = tapsim::followArch(members);
        if (followed[0].empty()) throw tapsim::InputError(path + ": no arch at tap " + std::to_string(taps[0]));
        // Periodic sides: a disk is drawn at its image nearest to `near`; between walls where it is.
        const auto nearImage = [&](tapsim::Vec2 p, tapsim::Vec2 near) {
            return geometry.periodic() ? near + geometry.separation(p, near) : p;
        };
        // The window: a square of side 14 d around the followed arch at T1, inside the box.
        const double d = scene.d, half = 7 * d;
        const tapsim::Vec2 first = packings[0].position[*followed[0].begin()];
        tapsim::Vec2 c{};
        for (int i : followed[0]) c += nearImage(packings[0].position[i], first);
        c *= 1.0 / static_cast<double>(followed[0].size());
        c.x = geometry.periodic() ? geometry.wrap(c.x) : std::clamp(c.x, half, geometry.width - half);
        c.y = std::max(c.y, half);
        const auto place = [&](tapsim::Vec2 p) { return nearImage(p, c); };
        std::ostringstream tsv;
        tsv.precision(10);
        tsv << "# window centre " << c.x << " " << c.y << ", side " << 2 * half << " L; arch sizes";
        for (const auto& f : followed) tsv << " " << f.size();
        tsv << "\n";
        for (std::size_t k = 0; k < packings.size(); ++k) {
            const tapsim::Packing& s = packings[k];
            const int tap = taps[k];
            tsv << "# tap " << tap << ": disks (x y radius followed in_arch)\n";
            for (int i = 0; i < s.size(); ++i) {
                const auto p = place(s.position[i]);
                if (std::fabs(p.x - c.x) > half + d || std::fabs(p.y - c.y) > half + d) continue;
                tsv << p.x << "\t" << p.y << "\t" << s.radius(i) << "\t" << followed[k].count(i) << "\t"
                    << members[k].count(i) << "\n";
            }
            tsv << "\n\n# tap " << tap << ": mutually stable pairs of every arch (x y dx dy)\n";
            std::map<int, std::set<int>> arches;
            for (const auto& [disk, m] : members[k]) arches[m.arch].insert(disk);
            for (const auto& [arch, disks] : arches) segments(tsv, members[k], disks, s, place);
            tsv << "\n\n# tap " << tap << ": the followed arch at the previous snapshot\n";
            const std::size_t previous = k > 0 ? k - 1 : k;
            segments(tsv, members[previous], k > 0 ? followed[previous] : std::set<int>{}, s, place);
            tsv << "\n\n# tap " << tap << ": the followed arch at the next snapshot\n";
            const std::size_t next = k + 1 < packings.size() ? k + 1 : k;
            segments(tsv, members[next], next > k ? followed[next] : std::set<int>{}, packings[next], place);
            tsv << "\n\n";
        }
        tapsim::writeFileAtomically(out, tsv.str());
        return 0;
    });
}
