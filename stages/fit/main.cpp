// fit: least-squares fits of the study's laws, and the Mittag-Leffler function.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "AtomicFile.h"
#include "Cli.h"
#include "Coverage.h"
#include "DataInput.h"
#include "Errors.h"
#include "FitJson.h"
#include "JsonReader.h"
#include "Laws.h"
#include "MittagLeffler.h"
#include "Sha256.h"

namespace {

const char* kAbout = R"(Fits a law of the study to data, or prints Mittag-Leffler values (fit mlf), or
one fitted value (fit param), or checks quoted errors against the spread of
fits of disjoint sets of runs (fit coverage).

  fit --model MODEL --in FILE --out FILE.json --x COLUMN --y COLUMN [options]

Models (fit/README.md gives the formulas, units and the JSON output):
  mittag-leffler    rho(t) = rho_inf - (rho_inf - rho_0) E_alpha[-(t/tau)^alpha]  (Eq. 6)
  stretched         rho(t) = rho_inf - (rho_inf - rho_0) exp[-(t/tau)^beta]
  power             tau = K xi^(-gamma/2), a line in log-log space              (Eq. 9)
  mobility          mu(t) = -(1/k)(1/t) E_{alpha,0}[-(t/tau)^alpha], fits k;
                    needs --tau and --alpha (from the mittag-leffler fit)        (Eq. 13)
  mobility-density  mu = c (1 - rho~)^m, a line in log-log space; reports
                    alpha_eff = 1/(m - 1) (Eq. 18: m = 1 + 1/alpha)
  tail              P(v) = A exp(-v/v0) over the tail of P(v)

The relaxation laws (mittag-leffler, stretched) hold rho_0 fixed at its
measured value, the mean over runs of y at t = 0 (Eq. 6: "the initial packing
fraction"), and fit rho_inf; --rho-0 free fits rho_0 too, --rho-inf steady
holds rho_inf at the mean over the last fifth of the taps. A measured level is
measured again in every bootstrap replica.

Input (--in): FILE.tsv or any text file: tab-separated, a header line naming
the columns; FILE.db / .sqlite / .sqlite3: an SQLite file, --table NAME names
the table.
)";

const char* kExit = R"(Exit status: 0 success (also when the fit did not converge: see "converged"
and "message" in the output); 2 bad input, with a message naming it; 1 other.
)";

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

double parseZ(const std::string& text, const std::string& what) { return tapsim::parseNumber(text, what, -1e300, 0.0); }

// fit mlf: E_{alpha,beta}(Z) of each Z, 17 significant digits.
struct MlfOptions {
    double alpha = 0, beta = 1;
    std::vector<std::string> z;
};

int runMlf(const MlfOptions& o) {
    const tapsim::MittagLeffler e(o.alpha, o.beta);
    std::vector<double> zs;  // all read before any is printed: bad input prints nothing
    if (!o.z.empty()) {
        for (const auto& z : o.z) zs.push_back(parseZ(z, "mlf: Z"));
    } else {
        // A blank line is refused, not skipped, so that the outputs line up with the inputs.
        std::string line;
        for (int lineNo = 1; std::getline(std::cin, line); ++lineNo) {
            if (!line.empty() && line.back() == '\r') line.pop_back();  // (CRLF, as the TSV reader takes it)
            zs.push_back(parseZ(line, "mlf: standard input, line " + std::to_string(lineNo)));
        }
    }
    for (double z : zs) std::printf("%.17g\n", e(z));
    return 0;
}

// fit param: one fitted value (or one of its errors) of a fit result.
struct ParamOptions {
    std::string file, name;
    bool error = false, bootstrapError = false;
};

int runParam(const ParamOptions& o) {
    const auto j = tapsim::readFitResult(o.file);
    if (!j["converged"].get<bool>())
        throw tapsim::InputError(o.file + ": the fit did not converge: " + j["message"].get<std::string>());
    const char* key = o.error ? "error" : o.bootstrapError ? "bootstrap_error" : "value";
    std::printf("%.17g\n", tapsim::fitParameter(tapsim::parameterOf(j, o.name, o.file), key,
                                                o.file + ": parameter " + o.name));
    return 0;
}

// fit coverage: the spread of the fits of disjoint sets of runs against the
// errors they quote (fit/Coverage.h), one TSV row per free parameter of the
// reference fit.
struct CoverageOptions {
    std::string reference, scene, out;
    std::vector<std::string> sets;
};

// The converged fits of the sets (with their files) and the runs of each
// set; InputError for a set given twice, of another law than the reference,
// of another size than the others, or sets of more runs than the reference.
struct SetFits {
    std::vector<nlohmann::json> fits;
    std::vector<std::string> files;  // the files of `fits`
    int runsPerSet = -1;
};
SetFits convergedSetFits(const CoverageOptions& o, const nlohmann::json& ref) {
    SetFits s;
    for (std::size_t k = 0; k < o.sets.size(); ++k) {
        const auto& f = o.sets[k];
        for (std::size_t i = 0; i < k; ++i) {
            std::error_code ec;
            if (f == o.sets[i] || std::filesystem::equivalent(f, o.sets[i], ec))
                throw tapsim::InputError(f + ": given twice; the sets must be disjoint");
        }
        auto j = tapsim::readFitResult(f);
        if (j["model"] != ref["model"])
            throw tapsim::InputError(f + ": a " + j["model"].get<std::string>() + " fit, the reference is " +
                                     ref["model"].get<std::string>());
        const int runs = j["runs"].get<int>();
        if (s.runsPerSet >= 0 && runs != s.runsPerSet)
            throw tapsim::InputError(f + ": fitted to " + std::to_string(runs) + " runs, the sets before it to " +
                                     std::to_string(s.runsPerSet) + ": the sets must be of equal size");
        s.runsPerSet = runs;
        if (j["converged"].get<bool>()) {
            s.fits.push_back(std::move(j));
            s.files.push_back(f);
        }
    }
    if (const int total = s.runsPerSet * static_cast<int>(o.sets.size()); total > ref["runs"].get<int>())
        throw tapsim::InputError("fit coverage: " + std::to_string(o.sets.size()) + " sets of " +
                                 std::to_string(s.runsPerSet) + " runs are " + std::to_string(total) +
                                 " runs, more than " + o.reference + "'s " + std::to_string(ref["runs"].get<int>()) +
                                 ": the sets must be disjoint sets of the reference's runs");
    return s;
}

// The coverage table: a row per free or measured parameter of the reference.
std::string coverageTable(const CoverageOptions& o, const nlohmann::json& ref, const SetFits& s) {
    const auto& fits = s.fits;
    const auto& fitFiles = s.files;
    const int runsPerSet = s.runsPerSet;
    std::ostringstream tsv;
    tsv.precision(6);
    tsv << "# The runs split into disjoint sets of runs_per_set runs, each fitted on its own (of_sets sets; those "
           "whose fit did not converge are left out). spread: the sample standard deviation of their values, the "
           "measured error of a fit of runs_per_set runs (spread_error: its error); mean_*_error: the mean of the "
           "errors those fits quote; *_coverage: the fraction of sets within one quoted error of the reference, "
           "the fit of all runs (about 0.68 for an honest error).\n";
    tsv << "scene\tparameter\tsets_converged\tof_sets\truns_per_set\treference\tspread\tspread_error"
           "\tmean_bootstrap_error\tbootstrap_coverage\tmean_covariance_error\tcovariance_coverage\n";
    for (const auto& [name, p] : ref["parameters"].items()) {
        if (p.value("fixed", false) && !p.value("measured", false)) continue;  // (given: no error to check)
        const double reference = tapsim::fitParameter(p, "value", o.reference + ": parameter " + name);
        std::vector<tapsim::SetFit> boot, cov;
        for (std::size_t k = 0; k < fits.size(); ++k) {
            const auto& q = tapsim::parameterOf(fits[k], name, fitFiles[k]);
            const std::string what = fitFiles[k] + ": parameter " + name;
            const double v = tapsim::fitParameter(q, "value", what);
            boot.push_back({v, tapsim::fitParameter(q, "bootstrap_error", what)});
            cov.push_back({v, tapsim::fitParameter(q, "error", what)});
        }
        tsv << o.scene << "\t" << name << "\t" << fits.size() << "\t" << o.sets.size() << "\t" << runsPerSet << "\t"
            << reference;
        if (fits.size() < 2) {
            tsv << "\tnan\tnan\tnan\tnan\tnan\tnan\n";
            continue;
        }
        const auto b = tapsim::coverageOf(boot, reference), c = tapsim::coverageOf(cov, reference);
        tsv << "\t" << b.spread << "\t" << b.spreadError << "\t" << b.meanQuoted << "\t" << b.coverage << "\t"
            << c.meanQuoted << "\t" << c.coverage << "\n";
    }
    return tsv.str();
}

int runCoverage(const CoverageOptions& o) {
    if (o.scene.empty() || o.scene.find_first_of("\t\n") != std::string::npos)
        throw tapsim::InputError("option --scene: expected a name without tabs or newlines, got \"" + o.scene + "\"");
    const auto ref = tapsim::readFitResult(o.reference);
    if (!ref["converged"].get<bool>())
        throw tapsim::InputError(o.reference + ": the reference fit did not converge: " +
                                 ref["message"].get<std::string>());
    if (o.sets.size() < 2)
        throw tapsim::InputError("fit coverage: a spread needs at least 2 sets of runs, got " +
                                 std::to_string(o.sets.size()));
    auto inputs = o.sets;
    inputs.push_back(o.reference);
    tapsim::checkOutput("--out", o.out, inputs);
    tapsim::writeFileAtomically(o.out, coverageTable(o, ref, convergedSetFits(o, ref)));
    return 0;
}

// --out and --curve are written together: both or, if one cannot be, neither.
void writeResult(const std::string& out, const nlohmann::json& j, const std::optional<std::string>& curve,
                 const std::string& curveText) {
    std::vector<std::pair<std::string, std::string>> files;
    if (curve) files.emplace_back(*curve, curveText);
    files.emplace_back(out, j.dump(2) + "\n");
    tapsim::writeFilesAtomically(files);
}

// fit --model ...: the options as given (`app` says which were).
struct FitCommand {
    std::string model, in, out, x, y, run, sigma, table, curve, cache, cacheFrom, rho0 = "measured", rhoInf = "free";
    double xMin = 0, xMax = 0, tau = -1, alpha = -1;
    int bootstrap = 200;
    std::uint64_t seed = 1;
};

// Whether an option was given, and its value then.
std::optional<std::string> givenValue(const CLI::App& app, const std::string& option, const std::string& value) {
    return app.count(option) > 0 ? std::optional(value) : std::nullopt;
}

// The fit's options, checked against the model and the columns.
tapsim::FitOptions fitOptionsOf(const CLI::App& app, const FitCommand& c, const tapsim::ColumnChoice& columns) {
    const std::string& model = c.model;
    tapsim::FitOptions o;
    if (app.count("--x-min") > 0) o.xMin = c.xMin; else if (tapsim::isTransientLaw(model)) o.xMin = tapsim::kTransientFrom;
    if (app.count("--x-max") > 0) o.xMax = c.xMax;
    if (o.xMax < o.xMin) throw tapsim::InputError("options --x-min and --x-max: empty range");
    if (model == "mobility") {
        if (c.tau < 0 || c.alpha < 0) throw tapsim::InputError("--model mobility needs --tau T and --alpha A");
        o.tau = c.tau;
        o.alpha = c.alpha;
    } else if (c.tau >= 0 || c.alpha >= 0) {
        throw tapsim::InputError("options --tau and --alpha apply to --model mobility only");
    }
    for (const char* option : {"--rho-0", "--rho-inf"})
        if (app.count(option) > 0 && !tapsim::isRelaxationLaw(model))
            throw tapsim::InputError(std::string("option ") + option +
                                     " applies to the relaxation laws (mittag-leffler, stretched) only");
    o.rho0 = c.rho0 == "free" ? tapsim::Level::fitted : tapsim::Level::measured;
    o.rhoInf = c.rhoInf == "steady" ? tapsim::Level::measured : tapsim::Level::fitted;
    o.bootstrapReplicas = c.bootstrap;
    o.seed = c.seed;
    if (columns.run && columns.sigma)
        throw tapsim::InputError("options --run and --sigma: not together (with --run the errors are those of the "
                                 "mean over runs)");
    // One column named twice would be fitted against itself, or group the runs by itself.
    const std::pair<const char*, std::optional<std::string>> named[] = {
        {"--x", columns.x}, {"--y", columns.y}, {"--run", columns.run}, {"--sigma", columns.sigma}};
    for (std::size_t i = 0; i < std::size(named); ++i)
        for (std::size_t k = 0; k < i; ++k)
            if (named[i].second && named[i].second == named[k].second)
                throw tapsim::InputError(std::string("options ") + named[k].first + " and " + named[i].first +
                                         ": both name column \"" + *named[i].second +
                                         "\"; the columns --x, --y, --run and --sigma must be distinct");
    for (const char* name : {"bootstrap", "seed"})
        if (!columns.run && app.count(std::string("--") + name) > 0)
            throw tapsim::InputError(std::string("option --") + name + ": the bootstrap is over runs; it needs --run");
    return o;
}

// InputError unless --out, --curve and the cache folders can be written
// (the cache folder is created).
void checkFitOutputs(const FitCommand& c, const std::optional<std::string>& curve,
                     const std::optional<std::string>& cache, const std::optional<std::string>& cacheFrom) {
    if (cacheFrom && !cache) throw tapsim::InputError("option --cache-from needs --cache DIR");
    tapsim::checkOutput("--out", c.out, {c.in});
    if (curve) {
        tapsim::checkOutput("--curve", *curve, {c.in});
        std::error_code ec;
        if (*curve == c.out || std::filesystem::equivalent(*curve, c.out, ec))
            throw tapsim::InputError("options --out and --curve: both name " + c.out + "; give two files");
    }
    for (const auto& [option, dir] : {std::pair{"--cache", cache}, std::pair{"--cache-from", cacheFrom}})
        if (dir && std::filesystem::exists(*dir) && !std::filesystem::is_directory(*dir))
            throw tapsim::InputError(std::string("option ") + option + ": " + *dir + " is a file, not a folder");
    if (std::error_code ec; cache && !std::filesystem::create_directories(*cache, ec) && ec)
        throw tapsim::InputError("option --cache: cannot create the folder " + *cache + ": " + ec.message());
}

// The name of this fit's result in a cache: the fit version, options and
// input, not file names.
std::string cacheKey(const FitCommand& c, const tapsim::ColumnChoice& columns, const std::optional<std::string>& table,
                     const tapsim::FitOptions& o, bool curve) {
    tapsim::Sha256 h;
    std::ostringstream o17;
    o17.precision(17);
    o17 << tapsim::kFitVersion << "\n" << c.model << "\n" << columns.x << "\n" << columns.y << "\n"
        << columns.run.value_or("-") << "\n" << columns.sigma.value_or("-") << "\n" << table.value_or("-") << "\n"
        << o.xMin << " " << o.xMax << " " << c.tau << " " << c.alpha << " " << o.bootstrapReplicas << " " << o.seed
        << " " << (curve ? "curve" : "-") << "\n";
    // (the levels only where they are not the defaults, which fit/VERSION names)
    if (tapsim::isRelaxationLaw(c.model) && (c.rho0 != "measured" || c.rhoInf != "free"))
        o17 << "rho_0 " << c.rho0 << " rho_inf " << c.rhoInf << "\n";
    h.update(o17.str());
    h.update(tapsim::readWholeFile(c.in));
    return h.hexDigest();
}

// Writes the cached result of key `key` (in --cache-from, else --cache) if
// there is one, with its curve if asked for; false if there is none.
bool writeCachedResult(const FitCommand& c, const std::string& key, const std::optional<std::string>& curve,
                       const std::optional<std::string>& cache, const std::optional<std::string>& cacheFrom) {
    for (const auto& dir : {cacheFrom, cache}) {
        if (!dir) continue;
        const std::string base = *dir + "/" + key;
        if (!std::filesystem::exists(base + ".json") || (curve && !std::filesystem::exists(base + ".curve.tsv")))
            continue;
        auto j = tapsim::readFitResult(base + ".json");
        j["input"]["file"] = c.in;
        writeResult(c.out, j, curve, curve ? tapsim::readWholeFile(base + ".curve.tsv") : "");
        std::cerr << "fit: " << c.model << " from " << base << ".json -> " << c.out << "\n";
        return true;
    }
    return false;
}

// The points of the fit, from a TSV file or a table of an SQLite file.
std::vector<tapsim::DataPoint> fitPoints(const std::string& in, const std::optional<std::string>& table,
                                         const tapsim::ColumnChoice& columns) {
    const bool sqlite = endsWith(in, ".db") || endsWith(in, ".sqlite") || endsWith(in, ".sqlite3");
    if (sqlite && !table) throw tapsim::InputError(in + ": an SQLite input needs --table NAME");
    if (!sqlite && table) throw tapsim::InputError("option --table applies to SQLite inputs (.db, .sqlite, .sqlite3)");
    return sqlite ? tapsim::readSqlitePoints(in, *table, columns) : tapsim::readTsvPoints(in, columns);
}

// The fitted law at every x of the fit range: columns x and y, tab-separated.
std::string curveTable(const tapsim::FitReport& report, const std::vector<tapsim::DataPoint>& points,
                       const tapsim::ColumnChoice& columns) {
    std::ostringstream tsv;
    tsv.precision(12);
    tsv << columns.x << "\t" << columns.y << "\n";
    for (const auto& [x, y] : tapsim::fittedCurve(report, points)) tsv << x << "\t" << y << "\n";
    return tsv.str();
}

int runFit(const CLI::App& app, const FitCommand& c) {
    for (const char* option : {"--model", "--in", "--out", "--x", "--y"})
        if (app.count(option) == 0) throw tapsim::InputError(std::string(option) + " is required (see --help)");
    if (c.in.empty()) throw tapsim::InputError("option --in: expected the path of a file to read, got \"\"");
    const auto& names = tapsim::lawNames();
    if (std::find(names.begin(), names.end(), c.model) == names.end())
        throw tapsim::InputError("option --model: unknown model \"" + c.model + "\" (see --help)");
    const tapsim::ColumnChoice columns{c.x, c.y, givenValue(app, "--run", c.run), givenValue(app, "--sigma", c.sigma)};
    const auto table = givenValue(app, "--table", c.table);
    const tapsim::FitOptions o = fitOptionsOf(app, c, columns);
    const auto curve = givenValue(app, "--curve", c.curve), cache = givenValue(app, "--cache", c.cache),
               cacheFrom = givenValue(app, "--cache-from", c.cacheFrom);
    checkFitOutputs(c, curve, cache, cacheFrom);
    const std::string key = cache ? cacheKey(c, columns, table, o, curve.has_value()) : "";
    if (cache && writeCachedResult(c, key, curve, cache, cacheFrom)) return 0;

    const auto points = fitPoints(c.in, table, columns);
    const tapsim::FitReport report = tapsim::fitLaw(c.model, points, o);
    // Points in the fit range, none of which the law can take (a log of P <= 0, ...): bad input, not a failed fit.
    if (report.points == 0 && report.leftOut > 0)
        throw tapsim::InputError(c.in + ": none of its points suits the " + c.model + " law: " + report.notes.front());
    nlohmann::json j = tapsim::fitReportJson(report);
    j["input"] = {{"file", c.in}, {"x", columns.x}, {"y", columns.y}};
    if (table) j["input"]["table"] = *table;
    if (columns.run) j["input"]["run"] = *columns.run;
    if (columns.sigma) j["input"]["sigma"] = *columns.sigma;
    const std::string curveText = curve ? curveTable(report, points, columns) : "";
    if (cache && curve) tapsim::writeFileAtomically(*cache + "/" + key + ".curve.tsv", curveText);
    if (cache) {
        j["cache_key"] = key;
        tapsim::writeFileAtomically(*cache + "/" + key + ".json", j.dump(2) + "\n");
    }
    writeResult(c.out, j, curve, curveText);
    std::cerr << "fit: " << c.model << (report.converged ? " converged" : " did not converge: " + report.message)
              << " (" << report.points << " points, chi2/dof " << report.chi2PerDof << ") -> " << c.out << "\n";
    return 0;
}

// The options of a fit (fit --model ...).
void addFitOptions(CLI::App& app, FitCommand& c) {
    app.add_option("--model", c.model, "the law to fit (above); required for a fit")->type_name("MODEL");
    app.add_option("--in", c.in, "the data (above)")->type_name("FILE");
    app.add_option("--out", c.out, "the result (written whole or not at all)")->type_name("FILE.json");
    app.add_option("--x", c.x, "abscissa (t in taps, xi, rho~ or v, by model)")->type_name("COLUMN");
    app.add_option("--y", c.y, "ordinate (rho, tau, mu or P)")->type_name("COLUMN");
    app.add_option("--table", c.table, "the table of an SQLite input")->type_name("NAME");
    app.add_option("--run", c.run,
                   "run identifier: the fit is made to the mean over runs,\n"
                   "weighted by its standard error, plus a bootstrap over runs")
        ->type_name("COLUMN");
    app.add_option("--sigma", c.sigma, "standard error of each y (not with --run)")->type_name("COLUMN");
    app.add_option("--curve", c.curve,
                   "also the fitted law at every x of the fit range, as\n"
                   "columns x and the y column's name (for plotting); written\n"
                   "with --out: both or neither")
        ->type_name("FILE.tsv");
    tapsim::addNumber(app, "--x-min", c.xMin, -1e300, 1e300,
                      "lower end of the fit range (default " +
                          std::to_string(static_cast<int>(tapsim::kTransientFrom)) +
                          " for mittag-leffler,\n"
                          "stretched and mobility: skips the transient; for tail: where\n"
                          "P has fallen to half its maximum right of the peak)");
    tapsim::addNumber(app, "--x-max", c.xMax, -1e300, 1e300, "upper end of the fit range (default: no limit)");
    tapsim::addNumber(app, "--tau", c.tau, 1e-300, 1e300, "the Mittag-Leffler tau (taps), for --model mobility")
        ->type_name("T");
    tapsim::addNumber(app, "--alpha", c.alpha, 1e-300, 1.0, "the Mittag-Leffler alpha, for --model mobility")
        ->type_name("A");
    tapsim::addInteger(app, "--bootstrap", c.bootstrap, 0, 100000,
                       "bootstrap replicas over runs (default 200; 0 = none; needs --run)");
    tapsim::addInteger(app, "--seed", c.seed, 1, 4294967295LL,
                       "seed of the bootstrap's random stream (default 1; needs --run;\n"
                       "GSL's mt19937 takes 32 bits and reads 0 as its default 4357)")
        ->type_name("S");
    app.add_option("--rho-0", c.rho0,
                   "measured (default: the mean over runs at t = 0, held fixed)\n"
                   "or free (fitted); mittag-leffler and stretched")
        ->check(CLI::IsMember({"measured", "free"}))
        ->type_name("HOW");
    app.add_option("--rho-inf", c.rhoInf,
                   "free (default: fitted) or steady (the mean over the last\n"
                   "fifth of the taps, held fixed); mittag-leffler and stretched")
        ->check(CLI::IsMember({"free", "steady"}))
        ->type_name("HOW");
    app.add_option("--cache", c.cache,
                   "reuse a result of the same fit: named by the SHA-256 of the\n"
                   "fit version (fit/VERSION), the options and the input's bytes, looked up in\n"
                   "--cache-from DIR (read only, may be missing) and in DIR,\n"
                   "and stored in DIR when it is computed")
        ->type_name("DIR");
    app.add_option("--cache-from", c.cacheFrom, "see --cache")->type_name("DIR");
}

// fit mlf: the Mittag-Leffler function's values.
CLI::App* addMlfCommand(CLI::App& app, MlfOptions& m) {
    auto* mlf = app.add_subcommand("mlf", "print E_{alpha,beta}(Z) for each Z <= 0 with 17 significant digits");
    mlf->description(
        "Prints E_{alpha,beta}(Z) for each Z <= 0 with 17 significant digits\n"
        "(0 < alpha <= 1, 0 <= beta <= 2, default beta = 1); the Z values are\n"
        "the arguments or, without them, one per line on standard input.\n");
    tapsim::addNumber(*mlf, "--alpha", m.alpha, 1e-300, 1.0, "alpha, in (0, 1]")->type_name("A")->required();
    tapsim::addNumber(*mlf, "--beta", m.beta, 0.0, 2.0, "beta, in [0, 2] (default 1)")->type_name("B");
    mlf->add_option("Z", m.z, "the arguments, each <= 0")->type_name("");
    return mlf;
}

// fit param: one value of a fit result.
CLI::App* addParamCommand(CLI::App& app, ParamOptions& p) {
    auto* param = app.add_subcommand("param", "print one fitted value (or its error) of a fit result");
    param->description(
        "Prints one fitted value of FILE.json (or, with --error, its error from the\n"
        "covariance; with --bootstrap-error, its error from the bootstrap over runs;\n"
        "NaN for a fixed parameter or a fit without bootstrap) with 17 significant digits.\n");
    param->add_option("FILE.json", p.file, "a result of fit")->type_name("")->required();
    param->add_option("NAME", p.name, "the parameter")->type_name("")->required();
    auto* errorFlag = param->add_flag("--error", p.error, "its covariance error instead of its value");
    param->add_flag("--bootstrap-error", p.bootstrapError, "its bootstrap error instead of its value")
        ->excludes(errorFlag);
    return param;
}

// fit coverage: quoted errors against the spread of fits of disjoint sets.
CLI::App* addCoverageCommand(CLI::App& app, CoverageOptions& cv) {
    auto* coverage = app.add_subcommand("coverage", "quoted errors against the spread of fits of disjoint sets of runs");
    coverage->description(
        "Writes FILE.tsv: for each fitted or measured parameter of the reference fit (all runs),\n"
        "the spread (sample standard deviation) of the SET.json fits, each of an\n"
        "equal number of disjoint runs, with its error; the mean bootstrap and\n"
        "covariance errors those fits quote; and the coverage of each, the fraction\n"
        "of sets within one quoted error of the reference (about 0.68 if honest).\n"
        "Sets whose fit did not converge are counted (of_sets), not used.\n");
    coverage->add_option("--reference", cv.reference, "the fit of all runs")->type_name("FILE.json")->required();
    coverage->add_option("--scene", cv.scene, "the scene, the first column")->type_name("NAME")->required();
    coverage->add_option("--out", cv.out, "the table (written whole)")->type_name("FILE.tsv")->required();
    coverage->add_option("SET.json", cv.sets, "the fits of the sets")->type_name("")->required();
    return coverage;
}

}  // namespace

int main(int argc, char** argv) {
    return tapsim::runMain("fit", [&] {
        CLI::App app{kAbout, "fit"};
        app.footer(kExit);
        FitCommand c;
        MlfOptions m;
        ParamOptions p;
        CoverageOptions cv;
        addFitOptions(app, c);
        const auto* mlf = addMlfCommand(app, m);
        const auto* param = addParamCommand(app, p);
        const auto* coverage = addCoverageCommand(app, cv);
        tapsim::parseOptions(app, argc, argv);
        if (mlf->parsed()) return runMlf(m);
        if (coverage->parsed()) return runCoverage(cv);
        if (param->parsed()) return runParam(p);
        return runFit(app, c);
    });
}
