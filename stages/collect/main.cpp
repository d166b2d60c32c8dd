// collect: one column pair (or several) of a table, from many run files, as
// the TSV data file of a figure: per run (for fits with a bootstrap over
// runs) or as the mean over runs with its standard error (for plotting);
// `collect tail`: the tail constant v0_pore of P(v) pooled over runs and taps;
// `collect states`: the equal-density states A1 and A2 of the memory effect.
#include <cctype>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include "AnalysisSettings.h"
#include "AtomicFile.h"
#include "Cli.h"
#include "Errors.h"
#include "FreeVolumes.h"
#include "JsonReader.h"
#include "RunFile.h"

namespace {
const char* kAbout = R"(Reads table T of every run file and writes FILE.tsv (written whole, then
renamed), a header line naming the columns, then one line per row:

  without --mean   run  X  Y1 Y2 ...     (run = the run file's run index)
  with --mean      X  Y1 Y1_sem ...  rows (mean over the rows that have X,
                                           standard error of that mean)

Subcommands (each with its own --help), given first: `collect tail` (the
pooled v0_pore of P(v)) and `collect states` (the states A1 and A2).

Numbers must be whole numbers of the text ("5abc" is refused). Rows with a
NULL in a Y column are left out (e.g. v0_pore where there are too few pores).
)";

const char* kExit = R"(Exit status: 0 done; 2 bad input (a missing table or column, a run without a
row in range or whose rows in range are all NULL in a Y column, a value that
is text, not a number).
)";

const char* kTailAbout = R"(The tail constant v0_pore of P(v) ~ exp(-v / v0_pore) (paper/model.md,
"Delaunay free volume"), by maximum likelihood from the pore histograms
(analysis_pore_histogram) of every run and of the taps A..B pooled: the
analyse stage's estimator (engine/analysis/FreeVolumes.h) over the bins
wholly at or above tail_from, each at its centre. tail_from and
tail_min_count are the runs' own analysis settings (analysis_settings, the
scene's analysis.pores); every run must have been analysed with the same.
Pooling matters: a dense packing holds only a few tail triangles.

FILE.tsv (written whole, then renamed) has a header line and one row per
group: xi (the runs' intensity at those taps; with --every: tap), v0_pore and
its standard error v0_pore / sqrt(n) in units of the disk area v_d, and n, the
tail triangles; NaN for v0_pore and its error where n < tail_min_count.
)";

const char* kTailExit = R"(Exit status: 0 done; 2 bad input (no histogram at a tap asked for, runs
analysed with different tail settings, taps A..B at several intensities
without --every).
)";

bool isIdentifier(const std::string& s) {
    if (s.empty()) return false;
    for (char c : s)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    return true;
}

std::string number(double x) {
    std::ostringstream s;
    s.precision(12);
    s << x;
    return s.str();
}

const char* kStatesAbout = R"(The equal-density states of the memory effect (paper/model.md, "Memory
effect protocol"): A1, the switched runs at the switch t_w = T (their last
tap at the first intensity); A2, the runs at constant xi_2 at the first tap
whose mean rho reaches rho(A1). Both inputs are mean rho(t) over runs as
`collect --mean` writes them (columns tap, rho, ...).

FILE.tsv (written whole, then renamed): a header `state tap rho` and the rows
A1 and A2 (tap in taps, rho dimensionless); A2 is NaN NaN when the constant
runs never reach rho(A1).
)";

const char* kStatesExit = R"(Exit status: 0 done; 2 bad input (a file that is not such a table, no tap T
in the switched runs).
)";

// The first two columns (tap, mean rho) of a table written by collect --mean.
std::vector<std::pair<double, double>> readMeanRho(const std::string& path) {
    std::istringstream in(tapsim::readWholeFile(path));
    std::string line;
    if (!std::getline(in, line) || line.rfind("tap\trho\t", 0) != 0)
        throw tapsim::InputError(path + ": expected the header of collect --mean --x tap --y rho (tap, rho, rho_sem, rows)");
    std::vector<std::pair<double, double>> rows;
    for (int n = 2; std::getline(in, line); ++n) {
        std::istringstream cells(line);
        std::string tap, rho;
        std::getline(cells, tap, '\t');
        std::getline(cells, rho, '\t');
        const std::string at = path + ", line " + std::to_string(n);
        const auto t = tapsim::parseInteger(tap, at + ": tap", -1, 1LL << 40);
        if (!rows.empty() && static_cast<double>(t) <= rows.back().first)
            throw tapsim::InputError(at + ": tap " + tap + " after tap " + number(rows.back().first) +
                                     ": expected one row per tap, in increasing order (collect --mean)");
        rows.emplace_back(static_cast<double>(t), tapsim::parseNumber(rho, at + ": rho", 0, 1));
    }
    return rows;
}

int runStates(int argc, char** argv) {
    CLI::App app{kStatesAbout, "collect states"};
    app.footer(kStatesExit);
    long long tw = -1;
    std::string switched, constant, out;
    tapsim::addInteger(app, "--tw", tw, 0, 1LL << 40, "the switch t_w, in taps")->type_name("T")->required();
    app.add_option("--switched", switched, "mean rho(t) of the switched runs (collect --mean)")->type_name("MEAN.tsv")->required();
    app.add_option("--constant", constant, "mean rho(t) of the runs at constant xi_2")->type_name("MEAN.tsv")->required();
    app.add_option("--out", out, "the TSV file to write")->type_name("FILE.tsv")->required();
    tapsim::parseOptions(app, argc - 1, argv + 1);
    tapsim::checkOutput("--out", out, {switched, constant});
    tapsim::checkDistinctFiles({switched, constant}, "options --switched and --constant");
    std::optional<double> a1;
    for (const auto& [tap, rho] : readMeanRho(switched))
        if (tap == static_cast<double>(tw)) a1 = rho;
    if (!a1) throw tapsim::InputError(switched + ": no tap " + std::to_string(tw) + " (t_w) in the switched runs");
    std::ostringstream tsv;
    tsv << "state\ttap\trho\nA1\t" << tw << "\t" << number(*a1) << "\nA2\t";
    bool reached = false;
    for (const auto& [tap, rho] : readMeanRho(constant))
        if (rho >= *a1) {
            tsv << number(tap) << "\t" << number(rho) << "\n";
            reached = true;
            break;
        }
    if (!reached) tsv << "NaN\tNaN\n";
    tapsim::writeFileAtomically(out, tsv.str());
    return 0;
}

// A read-only query of one run file: `bind` sets its parameters, each row is
// handed to `row`; an SQL error names the file and `hint` (what may be missing).
void query(const std::string& path, const std::string& sql, const std::string& hint,
           const std::function<void(sqlite3_stmt*)>& row, const std::function<void(sqlite3_stmt*)>& bind = {}) {
    sqlite3* db = nullptr;
    sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) {
        const std::string msg = sqlite3_errmsg(db);
        sqlite3_close(db);
        throw tapsim::InputError(path + ": " + msg + " (" + hint + ")");
    }
    struct Close {  // also when `row` throws
        sqlite3* db;
        sqlite3_stmt* st;
        ~Close() {
            sqlite3_finalize(st);
            sqlite3_close(db);
        }
    } close{db, st};
    if (bind) bind(st);
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) row(st);
    if (rc != SQLITE_DONE)  // a damaged file: not a shorter table
        throw tapsim::InputError(path + ": " + sqlite3_errmsg(db) + " while reading it (" + hint + ")");
}

const char* kPoresHint = "has `analyse` computed the pores of this run?";

int runTail(int argc, char** argv) {
    CLI::App app{kTailAbout, "collect tail"};
    app.footer(kTailExit);
    std::string taps, out;
    long long step = 0;
    std::vector<std::string> runs;
    app.add_option("--taps", taps, "the taps pooled; every run must hold a histogram at each")->type_name("A:B")->required();
    tapsim::addInteger(app, "--every", step, 1, 1LL << 40,
                       "one row per tap A, A + K, ... <= B (pooled over the runs), instead of one row for all of them")
        ->type_name("K");
    app.add_option("--out", out, "the TSV file to write")->type_name("FILE.tsv")->required();
    app.add_option("RUN.db", runs, "the run files")->type_name("")->required();
    tapsim::parseOptions(app, argc - 1, argv + 1);
    tapsim::checkDistinctFiles(runs, "the run files");
    tapsim::checkOutput("--out", out, runs);
    const auto colon = taps.find(':');
    if (colon == std::string::npos) throw tapsim::InputError("option --taps: expected A:B, got \"" + taps + "\"");
    const auto first = tapsim::parseInteger(taps.substr(0, colon), "option --taps", -1, 1LL << 40);
    const auto last = tapsim::parseInteger(taps.substr(colon + 1), "option --taps", first, 1LL << 40);

    // per group (the tap with --every, else one): the pooled bin counts
    std::map<long long, std::vector<long long>> bins;
    std::optional<std::string> settings;  // the runs' pore settings, canonical JSON
    tapsim::AnalysisSettings pores;        // those settings, read
    std::set<double> xis;
    for (const auto& path : runs) {
        const tapsim::RunFile file(path);  // checks that it is a run file
        std::string own;
        query(path, "SELECT settings FROM analysis_settings WHERE observable = 'pores'", kPoresHint,
              [&](sqlite3_stmt* st) { own = reinterpret_cast<const char*>(sqlite3_column_text(st, 0)); });
        if (own.empty()) throw tapsim::InputError(path + ": no pores in analysis_settings (analyse it with the pores observable)");
        if (settings && *settings != own)
            throw tapsim::InputError(path + ": analysed with the pore settings " + own + ", " + runs.front() +
                                     " with " + *settings + ": pool runs of one analysis only");
        if (!settings) {  // (the same text for every run)
            const std::string where = path + ": analysis_settings, observable pores";
            const auto parsed = tapsim::parseJson(own, where);
            if (!parsed.is_object() || !parsed.contains("pores"))
                throw tapsim::InputError(where + ": expected the pore settings {\"pores\": {...}}, got " + own +
                                         ": the file is damaged; analyse the run again");
            pores = tapsim::readAnalysisSettings(parsed, where);
        }
        settings = own;
        const std::string range = " WHERE tap >= " + std::to_string(first) + " AND tap <= " + std::to_string(last) +
                                  (step ? " AND (tap - " + std::to_string(first) + ") % " + std::to_string(step) + " = 0" : "");
        if (!step)
            query(path, "SELECT DISTINCT xi FROM taps" + range, kPoresHint, [&](sqlite3_stmt* st) { xis.insert(sqlite3_column_double(st, 0)); });
        std::set<long long> seen;
        query(path, "SELECT tap, bin, count FROM analysis_pore_histogram" + range, kPoresHint, [&](sqlite3_stmt* st) {
            const long long tap = sqlite3_column_int64(st, 0), bin = sqlite3_column_int64(st, 1);
            if (bin < 0 || bin >= tapsim::kFreeVolumeBins)
                throw tapsim::InputError(path + ": analysis_pore_histogram, tap " + std::to_string(tap) + ": bin " +
                                         std::to_string(bin) + " outside 0.." + std::to_string(tapsim::kFreeVolumeBins - 1));
            seen.insert(tap);
            auto& b = bins[step ? tap : 0];
            b.resize(tapsim::kFreeVolumeBins, 0);
            b[static_cast<std::size_t>(bin)] += sqlite3_column_int64(st, 2);
        });
        for (long long t = first; t <= last; t += step ? step : 1)
            if (!seen.count(t))
                throw tapsim::InputError(path + ": no pore histogram at tap " + std::to_string(t) +
                                         " (not kept or not analysed: data/README.md, analysis_pore_histogram)");
    }
    if (!step && xis.size() != 1)
        throw tapsim::InputError("taps " + taps + " ran at " + std::to_string(xis.size()) +
                                 " intensities: pool them per tap (--every) or narrow --taps");
    std::ostringstream tsv;
    tsv << (step ? "tap" : "xi") << "\tv0_pore (v_d)\tv0_pore_error (v_d)\ttail triangles\n";
    char line[128];
    for (const auto& [key, count] : bins) {
        const auto t = tapsim::exponentialTailOfBins(count, pores.tailFrom, pores.tailMinCount);
        tsv << (step ? std::to_string(key) : number(*xis.begin()));
        if (t.v0)
            std::snprintf(line, sizeof line, "\t%.6g\t%.3g\t%d\n", *t.v0, *t.error, t.count);
        else
            std::snprintf(line, sizeof line, "\tNaN\tNaN\t%d\n", t.count);
        tsv << line;
    }
    tapsim::writeFileAtomically(out, tsv.str());
    return 0;
}
}  // namespace

int main(int argc, char** argv) {
    return tapsim::runMain("collect", [&] {
        if (argc > 1 && std::string(argv[1]) == "tail") return runTail(argc, argv);
        if (argc > 1 && std::string(argv[1]) == "states") return runStates(argc, argv);
        CLI::App app{kAbout, "collect"};
        app.footer(kExit);
        std::string table, x, yList, whereText, out;
        double xMin = -1e300, xMax = 1e300;
        bool mean = false;
        std::vector<std::string> runs;
        app.add_option("--table", table, "e.g. analysis_rho, analysis_contacts, taps")->type_name("T")->required();
        app.add_option("--x", x, "the abscissa column (e.g. tap)")->type_name("COL")->required();
        app.add_option("--y", yList, "comma-separated ordinate columns")->type_name("COL[,COL...]")->required();
        const auto* whereOption = app.add_option("--where", whereText,
                                                 "keep the rows whose COL equals the number V (e.g. cutoff=1.04),\n"
                                                 "or, as COL=A:B, whose COL lies in [A, B] (e.g. tap=80:100:\n"
                                                 "with --mean the average then runs over those rows of every run),\n"
                                                 "or, as COL=WORD (a name: letters first), equals that text\n"
                                                 "(e.g. region=bulk)")
                                      ->type_name("COL=V|COL=A:B|COL=WORD");
        tapsim::addNumber(app, "--x-min", xMin, -1e300, 1e300, "keep X >= this");
        tapsim::addNumber(app, "--x-max", xMax, -1e300, 1e300, "keep X <= this");
        app.add_flag("--mean", mean, "the mean over runs with its standard error (above)");
        app.add_option("--out", out, "the TSV file to write")->type_name("FILE.tsv")->required();
        app.add_option("RUN.db", runs, "the run files")->type_name("")->required();
        tapsim::parseOptions(app, argc, argv);
        const std::optional<std::string> where = whereOption->count() ? std::optional<std::string>(whereText) : std::nullopt;
        const auto ys = tapsim::splitList(yList, "option --y");
        tapsim::checkDistinctFiles(runs, "the run files");
        tapsim::checkOutput("--out", out, runs);
        if (xMax < xMin) throw tapsim::InputError("options --x-min and --x-max: an empty range");
        if (ys.empty()) throw tapsim::InputError("option --y: expected one or more column names");
        std::string sql = "SELECT " + x;
        for (const auto& y : ys) sql += ", " + y;
        sql += " FROM " + table;
        double whereLo = 0, whereHi = 0;
        bool whereRange = false;  // COL=A:B: a run may hold several rows at one x
        std::string whereWord;  // COL=WORD: a text value
        for (const auto& name : std::vector<std::string>{table, x})
            if (!isIdentifier(name)) throw tapsim::InputError("\"" + name + "\" is not a table or column name");
        for (const auto& y : ys) {
            if (!isIdentifier(y)) throw tapsim::InputError("option --y: \"" + y + "\" is not a column name");
            if (y == x) throw tapsim::InputError("option --y: " + y + " is the abscissa (--x) too");
        }
        if (where) {
            const auto eq = where->find('=');
            const std::string col = where->substr(0, eq);
            if (eq == std::string::npos || !isIdentifier(col))
                throw tapsim::InputError("option --where: expected COLUMN=NUMBER, got \"" + *where + "\"");
            const std::string value = where->substr(eq + 1);
            const std::string what = "option --where " + *where;
            if (!value.empty() && std::isalpha(static_cast<unsigned char>(value[0]))) {
                if (!isIdentifier(value))
                    throw tapsim::InputError(what + ": expected a number, A:B or a name (letters, digits, _)");
                char* end = nullptr;  // (a word strtod reads whole, nan or inf: a number, which must be finite)
                if (std::strtod(value.c_str(), &end); *end == '\0') tapsim::parseNumber(value, what, -1e300, 1e300);
                whereWord = value;
                sql += " WHERE " + col + " = ?1";
            }
        }
        if (where && whereWord.empty()) {
            const auto eq = where->find('=');
            const std::string col = where->substr(0, eq);
            const std::string value = where->substr(eq + 1);
            const auto colon = value.find(':');
            const std::string what = "option --where " + *where;
            whereLo = tapsim::parseNumber(value.substr(0, colon), what, -1e300, 1e300);
            whereRange = colon != std::string::npos;
            whereHi = whereRange ? tapsim::parseNumber(value.substr(colon + 1), what, -1e300, 1e300) : whereLo;
            if (whereHi < whereLo)
                throw tapsim::InputError(what + ": expected LOW:HIGH with LOW <= HIGH");
            sql += " WHERE " + col + " >= ?1 - 1e-9 AND " + col + " <= ?2 + 1e-9";
        }
        sql += " ORDER BY " + x;

        std::ostringstream tsv;
        // per x: the values of each y over the runs
        std::map<double, std::vector<std::vector<double>>> byX;
        if (!mean) {
            tsv << "run\t" << x;
            for (const auto& y : ys) tsv << "\t" << y;
            tsv << "\n";
        }
        std::map<int, std::string> runIndices;  // each run once: the output names runs by their index
        for (const auto& path : runs) {
            const tapsim::RunFile file(path);  // checks that it is a run file
            if (const auto [it, fresh] = runIndices.emplace(file.runIndex(), path); !fresh)
                throw tapsim::InputError(path + " and " + it->second + ": both are run " + std::to_string(file.runIndex()) +
                                         " (the same run, or runs of two scenes): collect the runs of one scene, each once");
            int matched = 0, complete = 0;  // rows in range; those without a NULL value
            std::set<double> xsSeen;  // this run's x values (each once, unless --where gives a range)
            auto value = [&](sqlite3_stmt* st, int column, const std::string& name) {
                const int type = sqlite3_column_type(st, column);
                if (type == SQLITE_TEXT || type == SQLITE_BLOB)
                    throw tapsim::InputError(path + ": table " + table + ", column " + name + ": expected a number, got " +
                                             (type == SQLITE_TEXT ? "the text \"" +
                                                  std::string(reinterpret_cast<const char*>(sqlite3_column_text(st, column))) + "\""
                                                                  : std::string("a blob")));
                const double v = sqlite3_column_double(st, column);
                if (!std::isfinite(v))
                    throw tapsim::InputError(path + ": table " + table + ", column " + name + ": " + number(v) +
                                             " is not a finite number");
                return v;
            };
            auto row = [&](sqlite3_stmt* st) {
                if (sqlite3_column_type(st, 0) == SQLITE_NULL) return;
                const double xv = value(st, 0, x);
                if (xv < xMin || xv > xMax) return;
                if (!xsSeen.insert(xv).second && !whereRange)
                    throw tapsim::InputError(path + ": table " + table + " holds " + x + " = " + number(xv) +
                                             " in more than one row (rows that differ in another column, e.g. the "
                                             "cutoff of analysis_contacts): keep one of them with --where COL=V");
                ++matched;
                std::vector<double> v;
                bool null = false;
                for (std::size_t k = 0; k < ys.size(); ++k) {
                    const int column = static_cast<int>(k) + 1;
                    null = null || sqlite3_column_type(st, column) == SQLITE_NULL;
                    v.push_back(null ? 0.0 : value(st, column, ys[k]));
                }
                if (null) return;  // e.g. v0_pore where too few pores
                ++complete;
                if (mean) {
                    byX[xv].push_back(v);
                } else {
                    tsv << file.runIndex() << "\t" << number(xv);
                    for (double y : v) tsv << "\t" << number(y);
                    tsv << "\n";
                }
            };
            query(path, sql, "has `analyse` made table " + table + "?", row, [&](sqlite3_stmt* st) {
                if (!where) return;
                if (!whereWord.empty()) {
                    sqlite3_bind_text(st, 1, whereWord.c_str(), -1, SQLITE_TRANSIENT);
                    return;
                }
                sqlite3_bind_double(st, 1, whereLo);
                sqlite3_bind_double(st, 2, whereHi);
            });
            if (matched == 0)
                throw tapsim::InputError(path + ": table " + table + " has no rows in the range asked for" +
                                         (whereWord.empty() ? "" : " (--where " + *where + " matches text; for a "
                                                                    "column of numbers give a number)"));
            if (complete == 0)
                throw tapsim::InputError(path + ": table " + table + ": every one of its " + std::to_string(matched) +
                                         " rows in the range asked for has a NULL in " + yList +
                                         " (not computed there: see data/README.md)");
        }
        if (mean) {
            tsv << x;
            for (const auto& y : ys) tsv << "\t" << y << "\t" << y << "_sem";
            tsv << "\trows\n";
            for (const auto& [xv, samples] : byX) {
                tsv << number(xv);
                const double n = static_cast<double>(samples.size());
                for (std::size_t k = 0; k < ys.size(); ++k) {
                    double s = 0, s2 = 0;
                    for (const auto& v : samples) s += v[k];
                    const double m = s / n;
                    for (const auto& v : samples) s2 += (v[k] - m) * (v[k] - m);
                    const double sem = samples.size() > 1 ? std::sqrt(s2 / (n - 1) / n) : 0.0;
                    tsv << "\t" << number(m) << "\t" << number(sem);
                }
                tsv << "\t" << samples.size() << "\n";
            }
        }
        tapsim::writeFileAtomically(out, tsv.str());
        return 0;
    });
}
