// archtrack: the data of Fig. 6, one arch followed from snapshot to snapshot.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include <sqlite3.h>

#include "AtomicFile.h"
#include "Cli.h"
#include "Errors.h"
#include "RunFile.h"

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
};

// The arch members of run file `path` (of n disks) at `tap`, by disk.
std::map<int, Member> readMembers(const std::string& path, int tap, sqlite3_int64 n) {
    sqlite3* db = nullptr;
    sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* st = nullptr;
    const char* sql = "SELECT disk, arch, support_left, support_right FROM analysis_arch_members WHERE tap = ?";
    if (sqlite3_prepare_v2(db, sql, -1, &st, nullptr) != SQLITE_OK) {
        sqlite3_close(db);
        throw tapsim::InputError(path + ": no table analysis_arch_members (analyse it with arches)");
    }
    sqlite3_bind_int(st, 1, tap);
    std::map<int, Member> m;
    std::string bad;  // the first row naming no disk of the run (the file is damaged)
    int rc;
    while (bad.empty() && (rc = sqlite3_step(st)) == SQLITE_ROW) {
        const sqlite3_int64 disk = sqlite3_column_int64(st, 0), left = sqlite3_column_int64(st, 2),
                            right = sqlite3_column_int64(st, 3);
        const auto support = [n](sqlite3_int64 s) { return (s >= -4 && s <= -2) || (s >= 0 && s < n); };
        if (disk < 0 || disk >= n || !support(left) || !support(right))
            bad = "disk " + std::to_string(disk) + " with supports " + std::to_string(left) + ", " + std::to_string(right);
        else
            m[static_cast<int>(disk)] = {sqlite3_column_int(st, 1), static_cast<int>(left), static_cast<int>(right)};
    }
    // (a damaged file ends the rows with an error, not with fewer members)
    const std::string unread = bad.empty() && rc != SQLITE_DONE ? sqlite3_errmsg(db) : "";
    sqlite3_finalize(st);
    sqlite3_close(db);
    const std::string at = path + ": analysis_arch_members at tap " + std::to_string(tap) + ": ";
    if (!unread.empty()) throw tapsim::InputError(at + unread + ": the file is damaged; analyse the run again");
    if (!bad.empty())
        throw tapsim::InputError(at + bad + ", expected disks 0.." + std::to_string(n - 1) +
                                 " and supports among them or -2, -3, -4 (floor, walls): the file is damaged; "
                                 "analyse the run again");
    return m;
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
        for (const int tap : taps) {
            Snapshot s;
            s.tap = tap;
            s.position = file.snapshot(s.tap);
            s.members = readMembers(path, s.tap, static_cast<sqlite3_int64>(s.position.size()));
            snaps.push_back(std::move(s));
        }
        // the followed arch at every snapshot
        std::vector<std::set<int>> followed(snaps.size());
        {
            std::map<int, int> size;
            for (const auto& [disk, m] : snaps[0].members) ++size[m.arch];
            int first = -1, largest = 0;
            for (const auto& [arch, n] : size)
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
