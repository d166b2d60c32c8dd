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

#include "AnalysisSettings.h"
#include "AnalysisStore.h"
#include "AtomicFile.h"
#include "Cli.h"
#include "Errors.h"
#include "FreeVolumes.h"
#include "JsonReader.h"
#include "RunFile.h"
#include "Statistics.h"
#include "TableReader.h"

namespace {
const char* kAbout = R"(Reads table T of every run file and writes FILE.tsv (written whole, then
renamed), a header line naming the columns, then one line per row:

  without --mean   run  X  Y1 Y2 ...     (run = the run file's run index)
  with --mean      X  Y1 Y1_sem ...  rows (mean over the rows that have X,
                                           standard error of that mean:
                                           NaN for one row, which has no
                                           spread; fit/Statistics.h)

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

// A number as the tables write it: 12 significant digits, NaN (not measured) as "NaN".
std::string number(double x) {
    if (std::isnan(x)) return "NaN";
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

// The runs' pore settings, the same for each: `settings` holds those of the
// runs before `path` (as stored), `pores` them read.
void checkPoreSettings(const std::string& path, const std::string& firstRun, std::optional<std::string>& settings,
                       tapsim::AnalysisSettings& pores) {
    const std::string own = tapsim::readPoreSettings(path);
    if (own.empty()) throw tapsim::InputError(path + ": no pores in analysis_settings (analyse it with the pores observable)");
    if (settings && *settings != own)
        throw tapsim::InputError(path + ": analysed with the pore settings " + own + ", " + firstRun + " with " +
                                 *settings + ": pool runs of one analysis only");
    if (!settings) {  // (the same text for every run)
        const std::string where = path + ": analysis_settings, observable pores";
        const auto parsed = tapsim::parseJson(own, where);
        if (!parsed.is_object() || !parsed.contains("pores"))
            throw tapsim::InputError(where + ": expected the pore settings {\"pores\": {...}}, got " + own +
                                     ": the file is damaged; analyse the run again");
        pores = tapsim::readAnalysisSettings(parsed, where);
    }
    settings = own;
}

// The pore histograms of the runs pooled per group (the tap with a step,
// else one group 0) with their pore settings, and the intensities of the
// taps without a step. InputError for a run without a histogram at a tap
// of the range.
struct PooledPores {
    std::map<long long, std::vector<long long>> bins;
    tapsim::AnalysisSettings settings;
    std::set<double> xis;
};
PooledPores pooledPores(const std::vector<std::string>& runs, const tapsim::TapRange& range) {
    PooledPores pooled;
    std::optional<std::string> settings;
    for (const auto& path : runs) {
        const tapsim::RunFile file(path);  // checks that it is a run file
        checkPoreSettings(path, runs.front(), settings, pooled.settings);
        if (!range.step) pooled.xis.merge(tapsim::tapIntensities(path, range));
        const auto histograms = tapsim::readPoreHistograms(path, range);
        for (const auto& [tap, counts] : histograms) {
            auto& b = pooled.bins[range.step ? tap : 0];
            b.resize(tapsim::kFreeVolumeBins, 0);
            for (std::size_t k = 0; k < counts.size(); ++k) b[k] += counts[k];
        }
        for (long long t = range.first; t <= range.last; t += range.step ? range.step : 1)
            if (!histograms.count(t))
                throw tapsim::InputError(path + ": no pore histogram at tap " + std::to_string(t) +
                                         " (not kept or not analysed: data/README.md, analysis_pore_histogram)");
    }
    return pooled;
}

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
    const auto pooled = pooledPores(runs, {first, last, step});
    if (!step && pooled.xis.size() != 1)
        throw tapsim::InputError("taps " + taps + " ran at " + std::to_string(pooled.xis.size()) +
                                 " intensities: pool them per tap (--every) or narrow --taps");
    std::ostringstream tsv;
    tsv << (step ? "tap" : "xi") << "\tv0_pore (v_d)\tv0_pore_error (v_d)\ttail triangles\n";
    char line[128];
    for (const auto& [key, count] : pooled.bins) {
        const auto t = tapsim::exponentialTailOfBins(count, pooled.settings.tailFrom, pooled.settings.tailMinCount);
        tsv << (step ? std::to_string(key) : number(*pooled.xis.begin()));
        if (t.v0)
            std::snprintf(line, sizeof line, "\t%.6g\t%.3g\t%d\n", *t.v0, *t.error, t.count);
        else
            std::snprintf(line, sizeof line, "\tNaN\tNaN\t%d\n", t.count);
        tsv << line;
    }
    tapsim::writeFileAtomically(out, tsv.str());
    return 0;
}

// What collect reads of each run, from its options: the selection (X first,
// then the Ys) and the range of X kept.
struct Selection {
    tapsim::TableSelection rows;
    double xMin = -1e300, xMax = 1e300;
    bool whereRange = false;  // COL=A:B: a run may hold several rows at one x
};

struct CollectOptions {
    std::string table, x, yList, out;
    std::optional<std::string> where;
    double xMin = -1e300, xMax = 1e300;
    bool mean = false;
    std::vector<std::string> runs;
};

// The filter of --where COL=V, COL=A:B or COL=WORD, checked.
tapsim::RowFilter filterOf(const std::string& where) {
    const auto eq = where.find('=');
    tapsim::RowFilter f;
    f.column = where.substr(0, eq);
    if (eq == std::string::npos || !isIdentifier(f.column))
        throw tapsim::InputError("option --where: expected COLUMN=NUMBER, got \"" + where + "\"");
    const std::string value = where.substr(eq + 1);
    const std::string what = "option --where " + where;
    if (!value.empty() && std::isalpha(static_cast<unsigned char>(value[0]))) {
        if (!isIdentifier(value))
            throw tapsim::InputError(what + ": expected a number, A:B or a name (letters, digits, _)");
        char* end = nullptr;  // (a word strtod reads whole, nan or inf: a number, which must be finite)
        if (std::strtod(value.c_str(), &end); *end == '\0') tapsim::parseNumber(value, what, -1e300, 1e300);
        f.word = value;
        return f;
    }
    const auto colon = value.find(':');
    f.lo = tapsim::parseNumber(value.substr(0, colon), what, -1e300, 1e300);
    f.hi = colon != std::string::npos ? tapsim::parseNumber(value.substr(colon + 1), what, -1e300, 1e300) : f.lo;
    if (f.hi < f.lo) throw tapsim::InputError(what + ": expected LOW:HIGH with LOW <= HIGH");
    return f;
}

// The selection of the options, checked (also the files: distinct, and the
// output none of them).
Selection selectionOf(const CollectOptions& o) {
    const auto ys = tapsim::splitList(o.yList, "option --y");
    tapsim::checkDistinctFiles(o.runs, "the run files");
    tapsim::checkOutput("--out", o.out, o.runs);
    if (o.xMax < o.xMin) throw tapsim::InputError("options --x-min and --x-max: an empty range");
    if (ys.empty()) throw tapsim::InputError("option --y: expected one or more column names");
    for (const auto& name : std::vector<std::string>{o.table, o.x})
        if (!isIdentifier(name)) throw tapsim::InputError("\"" + name + "\" is not a table or column name");
    for (const auto& y : ys) {
        if (!isIdentifier(y)) throw tapsim::InputError("option --y: \"" + y + "\" is not a column name");
        if (y == o.x) throw tapsim::InputError("option --y: " + y + " is the abscissa (--x) too");
    }
    Selection s;
    s.rows.table = o.table;
    s.rows.columns = {o.x};
    s.rows.columns.insert(s.rows.columns.end(), ys.begin(), ys.end());
    if (o.where) {
        s.rows.filter = filterOf(*o.where);
        s.whereRange = !s.rows.filter->word && o.where->find(':') != std::string::npos;
    }
    s.rows.orderBy = o.x;
    s.xMin = o.xMin;
    s.xMax = o.xMax;
    return s;
}

// A cell of a run's table as a number: InputError naming the file, table and
// column for a text, a blob or a value that is not finite.
double numberOf(const tapsim::Cell& c, const std::string& path, const std::string& table, const std::string& name) {
    if (c.type == tapsim::Cell::Type::Text || c.type == tapsim::Cell::Type::Blob)
        throw tapsim::InputError(path + ": table " + table + ", column " + name + ": expected a number, got " +
                                 (c.type == tapsim::Cell::Type::Text ? "the text \"" + c.text + "\"" : std::string("a blob")));
    if (!std::isfinite(c.number))
        throw tapsim::InputError(path + ": table " + table + ", column " + name + ": " + number(c.number) +
                                 " is not a finite number");
    return c.number;
}

// Hands `keep` the X and the Ys of every row of one run in the selection's
// range without a NULL Y; InputError for a run with no row in range, or
// none without a NULL, and for an X held twice (unless --where gives a range).
void collectRun(const std::string& path, const Selection& s, const std::string& where,
                const std::function<void(double, const std::vector<double>&)>& keep) {
    const std::string& table = s.rows.table;
    const auto& names = s.rows.columns;
    int matched = 0, complete = 0;  // rows in range; those without a NULL value
    std::set<double> xsSeen;        // this run's x values (each once, unless --where gives a range)
    const auto row = [&](const std::vector<tapsim::Cell>& cells) {
        if (cells[0].type == tapsim::Cell::Type::Null) return;
        const double xv = numberOf(cells[0], path, table, names[0]);
        if (xv < s.xMin || xv > s.xMax) return;
        if (!xsSeen.insert(xv).second && !s.whereRange)
            throw tapsim::InputError(path + ": table " + table + " holds " + names[0] + " = " + number(xv) +
                                     " in more than one row (rows that differ in another column, e.g. the "
                                     "cutoff of analysis_contacts): keep one of them with --where COL=V");
        ++matched;
        std::vector<double> v;
        bool null = false;
        for (std::size_t k = 1; k < cells.size(); ++k) {
            null = null || cells[k].type == tapsim::Cell::Type::Null;
            v.push_back(null ? 0.0 : numberOf(cells[k], path, table, names[k]));
        }
        if (null) return;  // e.g. v0_pore where too few pores
        ++complete;
        keep(xv, v);
    };
    try {
        tapsim::forEachSelectedRow(path, s.rows, row);
    } catch (const tapsim::TableReadError& e) {
        throw tapsim::InputError(tapsim::readFailure(path, e, "has `analyse` made table " + table + "?"));
    }
    const bool word = s.rows.filter && s.rows.filter->word;
    if (matched == 0)
        throw tapsim::InputError(path + ": table " + table + " has no rows in the range asked for" +
                                 (word ? " (--where " + where + " matches text; for a column of numbers give a number)" : ""));
    if (complete == 0) {
        std::string ys;
        for (std::size_t k = 1; k < names.size(); ++k) ys += (k > 1 ? "," : "") + names[k];
        throw tapsim::InputError(path + ": table " + table + ": every one of its " + std::to_string(matched) +
                                 " rows in the range asked for has a NULL in " + ys +
                                 " (not computed there: see data/README.md)");
    }
}

// The mean table: per X, each Y's mean over the rows that have that X and
// its standard error (fit/Statistics.h: NaN for one row), then the rows.
std::string meanTable(const std::vector<std::string>& columns,
                      const std::map<double, std::vector<std::vector<double>>>& byX) {
    std::ostringstream tsv;
    tsv << columns[0];
    for (std::size_t k = 1; k < columns.size(); ++k) tsv << "\t" << columns[k] << "\t" << columns[k] << "_sem";
    tsv << "\trows\n";
    for (const auto& [xv, samples] : byX) {
        tsv << number(xv);
        for (std::size_t k = 0; k + 1 < columns.size(); ++k) {
            std::vector<double> sample;
            for (const auto& v : samples) sample.push_back(v[k]);
            const auto e = tapsim::meanWithError(sample);
            tsv << "\t" << number(e.value) << "\t" << number(e.error);
        }
        tsv << "\t" << samples.size() << "\n";
    }
    return tsv.str();
}

// The table of the runs (per run, or with --mean the mean over runs);
// InputError for two files of one run index.
std::string collectTable(const CollectOptions& o, const Selection& s) {
    std::ostringstream tsv;
    std::map<double, std::vector<std::vector<double>>> byX;  // per x: the values of each y over the runs
    if (!o.mean) {
        for (std::size_t k = 0; k < s.rows.columns.size(); ++k) tsv << (k ? "\t" : "run\t") << s.rows.columns[k];
        tsv << "\n";
    }
    std::map<int, std::string> runIndices;  // each run once: the output names runs by their index
    for (const auto& path : o.runs) {
        const tapsim::RunFile file(path);  // checks that it is a run file
        if (const auto [it, fresh] = runIndices.emplace(file.runIndex(), path); !fresh)
            throw tapsim::InputError(path + " and " + it->second + ": both are run " + std::to_string(file.runIndex()) +
                                     " (the same run, or runs of two scenes): collect the runs of one scene, each once");
        collectRun(path, s, o.where.value_or(""), [&](double xv, const std::vector<double>& v) {
            if (o.mean) {
                byX[xv].push_back(v);
                return;
            }
            tsv << file.runIndex() << "\t" << number(xv);
            for (double y : v) tsv << "\t" << number(y);
            tsv << "\n";
        });
    }
    return o.mean ? meanTable(s.rows.columns, byX) : tsv.str();
}
}  // namespace

int main(int argc, char** argv) {
    return tapsim::runMain("collect", [&] {
        if (argc > 1 && std::string(argv[1]) == "tail") return runTail(argc, argv);
        if (argc > 1 && std::string(argv[1]) == "states") return runStates(argc, argv);
        CLI::App app{kAbout, "collect"};
        app.footer(kExit);
        CollectOptions o;
        std::string whereText;
        app.add_option("--table", o.table, "e.g. analysis_rho, analysis_contacts, taps")->type_name("T")->required();
        app.add_option("--x", o.x, "the abscissa column (e.g. tap)")->type_name("COL")->required();
        app.add_option("--y", o.yList, "comma-separated ordinate columns")->type_name("COL[,COL...]")->required();
        const auto* whereOption = app.add_option("--where", whereText,
                                                 "keep the rows whose COL equals the number V (e.g. cutoff=1.04),\n"
                                                 "or, as COL=A:B, whose COL lies in [A, B] (e.g. tap=80:100:\n"
                                                 "with --mean the average then runs over those rows of every run),\n"
                                                 "or, as COL=WORD (a name: letters first), equals that text\n"
                                                 "(e.g. region=bulk)")
                                      ->type_name("COL=V|COL=A:B|COL=WORD");
        tapsim::addNumber(app, "--x-min", o.xMin, -1e300, 1e300, "keep X >= this");
        tapsim::addNumber(app, "--x-max", o.xMax, -1e300, 1e300, "keep X <= this");
        app.add_flag("--mean", o.mean, "the mean over runs with its standard error (above)");
        app.add_option("--out", o.out, "the TSV file to write")->type_name("FILE.tsv")->required();
        app.add_option("RUN.db", o.runs, "the run files")->type_name("")->required();
        tapsim::parseOptions(app, argc, argv);
        if (whereOption->count()) o.where = whereText;
        const Selection selection = selectionOf(o);
        tapsim::writeFileAtomically(o.out, collectTable(o, selection));
        return 0;
    });
}
