// archtrack: the data of Fig. 6, one arch followed from snapshot to snapshot.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "AtomicFile.h"
#include "Cli.h"
#include "Errors.h"
#include "RunFile.h"
#include "Sqlite.h"

namespace {
const char* kAbout = R"(Follows one arch through the kept snapshots T1, T2, ... of an analysed run
(tables snapshots and analysis_arch_members): at T1 the largest arch; at each
later tap the arch that shares most disks with the one followed before (ties:
the larger). The window is a square of side 14 d centred on the arch at T1.
FILE.tsv holds, per tap k, four gnuplot index blocks (units L):
  4k    the disks in the window: x y radius in_followed_arch(1/0) in_an_arch(1/0)
  4k+1  segments joining mutually stable disks of every arch: x y dx dy
  4k+2  the followed arch's segments at the previous snapshot (NaN at T1)
  4k+3  ... at the next snapshot (NaN at the last)
)";

const char* kExit = "Exit status: 0 done; 2 bad input (tap not kept or not analysed for arches).\n";

struct Member {
    int arch, left, right;
};

struct Snapshot {
    int tap;
    std::vector<tapsim::Vec2> position;
    std::map<int, Member> members;  // disk -> its arch and supports
    std::map<int, int> sizes;       // arch -> its members
};

// The arch members of snapshot `snap` (its tap and positions read) from run
// file `db`, checked against the tap's counts in analysis_arches.
void readMembers(tapsim::Database& db, Snapshot& snap) {
    const int tap = snap.tap;
    const auto n = static_cast<std::int64_t>(snap.position.size());
    const auto damaged = [&](const std::string& what) {
        throw tapsim::InputError(db.path() + ": analysis_arch_members at tap " + std::to_string(tap) + ": " + what +
                                 ": the file is damaged; analyse the run again");
    };
    tapsim::Statement s(db, "SELECT disk, arch, support_left, support_right FROM analysis_arch_members WHERE tap = ?");
    s.bind(1, tap);
    auto& m = snap.members;
    auto& sizes = snap.sizes;
    while (s.step()) {
        const std::int64_t disk = s.integer(0), left = s.integer(2), right = s.integer(3);
        const auto support = [n](std::int64_t k) { return (k >= -4 && k <= -2) || (k >= 0 && k < n); };
        if (disk < 0 || disk >= n || !support(left) || !support(right))
            damaged("disk " + std::to_string(disk) + " with supports " + std::to_string(left) + ", " +
                    std::to_string(right) + ", expected disks 0.." + std::to_string(n - 1) +
                    " and supports among them or -2, -3, -4 (floor, walls)");
        const int arch = static_cast<int>(s.integer(1));
        m[static_cast<int>(disk)] = {arch, static_cast<int>(left), static_cast<int>(right)};
        ++sizes[arch];
    }
    int largest = 0;
    for (const auto& [arch, size] : sizes) largest = std::max(largest, size);
    tapsim::Statement a(db, "SELECT arches, disks_in_arches, largest FROM analysis_arches WHERE tap = ?");
    a.bind(1, tap);
    const std::string counted = std::to_string(sizes.size()) + " arches of " + std::to_string(m.size()) +
                                " disks in all, the largest of " + std::to_string(largest);
    if (!a.step()) damaged(counted + ", but analysis_arches has no row of this tap");
    if (a.integer(0) != static_cast<std::int64_t>(sizes.size()) || a.integer(1) != static_cast<std::int64_t>(m.size()) ||
        a.integer(2) != largest)
        damaged(counted + ", but analysis_arches counts " + a.text(0) + " arches of " + a.text(1) +
                " disks, the largest of " + a.text(2));
}

std::set<int> archDisks(const Snapshot& s, int arch) {
    std::set<int> d;
    for (const auto& [disk, m] : s.members)
        if (m.arch == arch) d.insert(disk);
    return d;
}

// The arch at s sharing most disks with `previous` (ties: the larger), or -1.
int follow(const Snapshot& s, const std::set<int>& previous) {
    std::map<int, std::pair<int, int>> score;  // arch -> (shared, size)
    for (const auto& [disk, m] : s.members) {
        auto& sc = score[m.arch];
        sc.first += previous.count(disk) ? 1 : 0;
        sc.second += 1;
    }
    int best = -1;
    std::pair<int, int> bestScore{0, 0};
    for (const auto& [arch, sc] : score)
        if (sc > bestScore) { best = arch; bestScore = sc; }
    return best;
}

// Segments joining the mutually stable pairs of the given disks (each one a
// support of the other), at the positions of snapshot `at`.
void segments(std::ostringstream& out, const Snapshot& of, const std::set<int>& disks, const Snapshot& at) {
    int n = 0;
    auto supports = [&](int i, int j) {
        const Member& m = of.members.at(i);
        return m.left == j || m.right == j;
    };
    for (int i : disks)
        for (int j : disks)
            if (i < j && supports(i, j) && supports(j, i)) {
                const auto a = at.position[i], b = at.position[j];
                out << a.x << "\t" << a.y << "\t" << b.x - a.x << "\t" << b.y - a.y << "\n";
                ++n;
            }
    if (n == 0) out << "NaN\tNaN\tNaN\tNaN\n";  // keeps the block, so gnuplot's index counts it
}
}  // namespace

int main(int argc, char** argv) {
    return tapsim::runMain("archtrack", [&] {
        CLI::App app{kAbout, "archtrack"};
        app.footer(kExit);
        std::string tapList, out, path;
        app.add_option("--taps", tapList, "the kept snapshots to follow the arch through, in order")
            ->type_name("T1,T2,...")
            ->required();
        app.add_option("--out", out, "the TSV file to write")->type_name("FILE.tsv")->required();
        app.add_option("RUN.db", path, "the analysed run file")->type_name("")->required();
        tapsim::parseOptions(app, argc, argv);
        tapsim::checkOutput("--out", out, {path});
        const tapsim::RunFile file(path);
        std::vector<Snapshot> snaps;
        std::vector<int> taps;
        for (const auto& t : tapsim::splitList(tapList, "option --taps")) {
            taps.push_back(static_cast<int>(tapsim::parseInteger(t, "option --taps", -1, 1 << 30)));
            if (taps.size() > 1 && taps.back() <= taps[taps.size() - 2])
                throw tapsim::InputError("option --taps: expected increasing taps, got " + std::to_string(taps.back()) +
                                         " after " + std::to_string(taps[taps.size() - 2]));
        }
        const auto tables = file.analysisTables();
        if (std::find(tables.begin(), tables.end(), "analysis_arch_members") == tables.end())
            throw tapsim::InputError(path + ": no table analysis_arch_members (analyse it with arches)");
        tapsim::Database db(path, tapsim::Database::Mode::ReadOnly);
        for (const int tap : taps) {
            Snapshot s;
            s.tap = tap;
            s.position = file.snapshot(s.tap);
            readMembers(db, s);
            snaps.push_back(std::move(s));
        }
        // the followed arch at every snapshot
        std::vector<std::set<int>> followed(snaps.size());
        {
            int first = -1, largest = 0;
            for (const auto& [arch, n] : snaps[0].sizes)
                if (n > largest) { first = arch; largest = n; }
            if (first < 0) throw tapsim::InputError(path + ": no arch at tap " + std::to_string(snaps[0].tap));
            followed[0] = archDisks(snaps[0], first);
            for (std::size_t k = 1; k < snaps.size(); ++k) {
                const int a = follow(snaps[k], followed[k - 1]);
                if (a >= 0) followed[k] = archDisks(snaps[k], a);
            }
        }
        const double d = file.scene().d, half = 7 * d;
        tapsim::Vec2 c{};
        for (int i : followed[0]) c += snaps[0].position[i];
        c *= 1.0 / static_cast<double>(followed[0].size());
        c.x = std::clamp(c.x, half, file.scene().box.width - half);
        c.y = std::max(c.y, half);
        std::ostringstream tsv;
        tsv.precision(10);
        tsv << "# window centre " << c.x << " " << c.y << ", side " << 2 * half << " L; arch sizes";
        for (const auto& f : followed) tsv << " " << f.size();
        tsv << "\n";
        for (std::size_t k = 0; k < snaps.size(); ++k) {
            const Snapshot& s = snaps[k];
            tsv << "# tap " << s.tap << ": disks (x y radius followed in_arch)\n";
            for (std::size_t i = 0; i < s.position.size(); ++i) {
                const auto p = s.position[i];
                if (std::fabs(p.x - c.x) > half + d || std::fabs(p.y - c.y) > half + d) continue;
                tsv << p.x << "\t" << p.y << "\t" << 0.5 * d << "\t" << followed[k].count(static_cast<int>(i))
                    << "\t" << s.members.count(static_cast<int>(i)) << "\n";
            }
            tsv << "\n\n# tap " << s.tap << ": mutually stable pairs of every arch (x y dx dy)\n";
            std::map<int, std::set<int>> arches;
            for (const auto& [disk, m] : s.members) arches[m.arch].insert(disk);
            for (const auto& [arch, disks] : arches) segments(tsv, s, disks, s);
            tsv << "\n\n# tap " << s.tap << ": the followed arch at the previous snapshot\n";
            segments(tsv, snaps[k > 0 ? k - 1 : k], k > 0 ? followed[k - 1] : std::set<int>{}, snaps[k]);
            tsv << "\n\n# tap " << s.tap << ": the followed arch at the next snapshot\n";
            const std::size_t next = k + 1 < snaps.size() ? k + 1 : k;
            segments(tsv, snaps[next], next > k ? followed[next] : std::set<int>{}, snaps[next]);
            tsv << "\n\n";
        }
        tapsim::writeFileAtomically(out, tsv.str());
        return 0;
    });
}
