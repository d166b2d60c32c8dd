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
#include "DataInput.h"
#include "Errors.h"
#include "FitJson.h"
#include "JsonReader.h"
#include "Laws.h"
#include "MittagLeffler.h"
#include "Sha256.h"

namespace {

const char* help = R"(fit: fit a law of the study to data, or print Mittag-Leffler values.

Usage:
  fit --model MODEL --in FILE --out FILE.json --x COLUMN --y COLUMN [options]
  fit mlf --alpha A [--beta B] Z...      (or Z values one per line on standard input)
  fit param FILE.json NAME [--error]     one fitted value (or its error; NaN for a
                                         fixed parameter), 17 digits

Models (fit/README.md gives the formulas, units and the JSON output):
  mittag-leffler    rho(t) = rho_inf - (rho_inf - rho_0) E_alpha[-(t/tau)^alpha]  (Eq. 6)
  stretched         rho(t) = rho_inf - (rho_inf - rho_0) exp[-(t/tau)^beta]
  power             tau = K xi^(-gamma/2), a line in log-log space              (Eq. 9)
  mobility          mu(t) = -(1/k)(1/t) E_{alpha,0}[-(t/tau)^alpha], fits k;
                    needs --tau and --alpha (from the mittag-leffler fit)        (Eq. 13)
  mobility-density  mu = c (1 - rho~)^m, a line in log-log space; reports
                    alpha_eff = 1/(m - 1) (Eq. 18: m = 1 + 1/alpha)
  tail              P(v) = A exp(-v/v0) over the tail of P(v)

Input (--in):
  FILE.tsv or any text file: tab-separated, a header line naming the columns.
  FILE.db / .sqlite / .sqlite3: an SQLite file; --table NAME names the table.
  --x COLUMN        abscissa (t in taps, xi, rho~ or v, by model)
  --y COLUMN        ordinate (rho, tau, mu or P)
  --run COLUMN      run identifier: the fit is made to the mean over runs,
                    weighted by its standard error, plus a bootstrap over runs
  --sigma COLUMN    standard error of each y (not with --run)

Options:
  --out FILE.json   the result (written whole or not at all)
  --curve FILE.tsv  also the fitted law at every x of the fit range, as
                    columns x and the y column's name (for plotting); written
                    with --out: both or neither
  --x-min X         lower end of the fit range (default 5 for mittag-leffler,
                    stretched and mobility: skips the transient; for tail: where
                    P has fallen to half its maximum right of the peak)
  --x-max X         upper end of the fit range (default: no limit)
  --tau T --alpha A the Mittag-Leffler tau (taps) and alpha, for --model mobility
  --bootstrap N     bootstrap replicas over runs (default 200; 0 = none; needs --run)
  --seed S          seed of the bootstrap's random stream (default 1; needs --run)
  --cache DIR       reuse a result of the same fit: named by the SHA-256 of the
                    fit code, the options and the input's bytes, looked up in
                    --cache-from DIR (read only, may be missing) and in DIR,
                    and stored in DIR when it is computed

fit mlf prints E_{alpha,beta}(Z) for each Z <= 0 with 17 significant digits
(0 < alpha <= 1, 0 <= beta <= 2, default beta = 1).

Exit status: 0 success (also when the fit did not converge: see "converged"
and "message" in the output); 2 bad input, with a message naming it; 1 other.
)";

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

double parseZ(const std::string& text) { return tapsim::parseNumber(text, "mlf: Z", -1e300, 0.0); }

int runMlf(tapsim::CommandLine& cli) {
    const double alpha = cli.number("alpha", 1e-300, 1.0, -1.0);
    if (alpha <= 0.0) throw tapsim::InputError("mlf: option --alpha is required, in (0, 1]");
    const double beta = cli.number("beta", 0.0, 2.0, 1.0);
    cli.finish();
    const tapsim::MittagLeffler e(alpha, beta);
    auto print = [&](const std::string& text) {
        std::printf("%.17g\n", e(parseZ(text)));
    };
    const auto& args = cli.positional();
    if (args.size() > 1) {
        for (std::size_t i = 1; i < args.size(); ++i)
            if (args[i] != "--") print(args[i]);
    } else {
        std::string line;
        while (std::getline(std::cin, line))
            if (!line.empty()) print(line);
    }
    return 0;
}

int runParam(tapsim::CommandLine& cli) {
    const bool error = cli.flag("error");
    cli.finish();
    const auto& args = cli.positional();
    if (args.size() != 3) throw tapsim::InputError("param: expected FILE.json NAME (see --help)");
    const auto j = tapsim::readFitResult(args[1]);
    if (!j["converged"].get<bool>())
        throw tapsim::InputError(args[1] + ": the fit did not converge: " + j["message"].get<std::string>());
    const auto& p = j["parameters"];
    if (!p.contains(args[2])) throw tapsim::InputError(args[1] + ": no parameter \"" + args[2] + "\"");
    std::printf("%.17g\n", tapsim::fitParameter(p[args[2]], error ? "error" : "value",
                                                 args[1] + ": parameter " + args[2]));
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

int runFit(tapsim::CommandLine& cli) {
    const std::string model = cli.required("model");
    bool known = false;
    for (const auto& n : tapsim::lawNames()) known = known || n == model;
    if (!known) throw tapsim::InputError("option --model: unknown model \"" + model + "\" (see --help)");
    const std::string in = cli.required("in"), out = cli.required("out");
    tapsim::ColumnChoice columns{cli.required("x"), cli.required("y"), cli.option("run"), cli.option("sigma")};
    const auto table = cli.option("table");
    tapsim::FitOptions o;
    const bool transient = model == "mittag-leffler" || model == "stretched" || model == "mobility";
    o.xMin = cli.number("x-min", -1e300, 1e300, transient ? 5.0 : o.xMin);
    o.xMax = cli.number("x-max", -1e300, 1e300, o.xMax);
    if (o.xMax < o.xMin) throw tapsim::InputError("options --x-min and --x-max: empty range");
    const double tau = cli.number("tau", 1e-300, 1e300, -1.0);
    const double alpha = cli.number("alpha", 1e-300, 1.0, -1.0);
    if (model == "mobility") {
        if (tau < 0 || alpha < 0) throw tapsim::InputError("--model mobility needs --tau T and --alpha A");
        o.tau = tau;
        o.alpha = alpha;
    } else if (tau >= 0 || alpha >= 0) {
        throw tapsim::InputError("options --tau and --alpha apply to --model mobility only");
    }
    o.bootstrapReplicas = static_cast<int>(cli.integer("bootstrap", 0, 100000, 200));
    o.seed = static_cast<std::uint64_t>(cli.integer("seed", 0, 1LL << 62, 1));
    if (columns.run && columns.sigma)
        throw tapsim::InputError("options --run and --sigma: not together (with --run the errors are those of the "
                                 "mean over runs)");
    for (const char* name : {"bootstrap", "seed"})
        if (!columns.run && cli.option(name))
            throw tapsim::InputError(std::string("option --") + name + ": the bootstrap is over runs; it needs --run");
    const auto curve = cli.option("curve");
    const auto cache = cli.option("cache");
    const auto cacheFrom = cli.option("cache-from");
    cli.finish();
    if (cacheFrom && !cache) throw tapsim::InputError("option --cache-from needs --cache DIR");

    // The name of this fit's result: code, options and input, not file names.
    std::string key;
    if (cache) {
        tapsim::Sha256 h;
        std::ostringstream o17;
        o17.precision(17);
        o17 << TAPSIM_FIT_CODE_HASH << "\n" << model << "\n" << columns.x << "\n" << columns.y << "\n"
            << columns.run.value_or("-") << "\n" << columns.sigma.value_or("-") << "\n" << table.value_or("-") << "\n"
            << o.xMin << " " << o.xMax << " " << tau << " " << alpha << " " << o.bootstrapReplicas << " " << o.seed
            << " " << (curve ? "curve" : "-") << "\n";
        h.update(o17.str());
        h.update(tapsim::readWholeFile(in));
        key = h.hexDigest();
        for (const auto& dir : {cacheFrom, cache}) {
            if (!dir) continue;
            const std::string base = *dir + "/" + key;
            if (!std::filesystem::exists(base + ".json") || (curve && !std::filesystem::exists(base + ".curve.tsv")))
                continue;
            auto j = tapsim::readFitResult(base + ".json");
            j["input"]["file"] = in;
            writeResult(out, j, curve, curve ? tapsim::readWholeFile(base + ".curve.tsv") : "");
            std::cerr << "fit: " << model << " from " << base << ".json -> " << out << "\n";
            return 0;
        }
    }

    const bool sqlite = endsWith(in, ".db") || endsWith(in, ".sqlite") || endsWith(in, ".sqlite3");
    if (sqlite && !table) throw tapsim::InputError(in + ": an SQLite input needs --table NAME");
    if (!sqlite && table) throw tapsim::InputError("option --table applies to SQLite inputs (.db, .sqlite, .sqlite3)");
    const auto points = sqlite ? tapsim::readSqlitePoints(in, *table, columns) : tapsim::readTsvPoints(in, columns);

    const tapsim::FitReport report = tapsim::fitLaw(model, points, o);
    nlohmann::json j = tapsim::fitReportJson(report);
    j["input"] = {{"file", in}, {"x", columns.x}, {"y", columns.y}};
    if (table) j["input"]["table"] = *table;
    if (columns.run) j["input"]["run"] = *columns.run;
    if (columns.sigma) j["input"]["sigma"] = *columns.sigma;
    std::string curveText;
    if (curve) {
        std::ostringstream tsv;
        tsv.precision(12);
        tsv << columns.x << "\t" << columns.y << "\n";
        std::vector<double> xs;
        for (const auto& p : points)
            if (p.x >= report.xMin && p.x <= report.xMax) xs.push_back(p.x);
        std::sort(xs.begin(), xs.end());
        xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
        if (report.converged)
            for (double x : xs) tsv << x << "\t" << tapsim::evaluateLaw(report, x) << "\n";
        curveText = tsv.str();
        if (cache) {
            std::filesystem::create_directories(*cache);
            tapsim::writeFileAtomically(*cache + "/" + key + ".curve.tsv", tsv.str());
        }
    }
    if (cache) {
        j["cache_key"] = key;
        std::filesystem::create_directories(*cache);
        tapsim::writeFileAtomically(*cache + "/" + key + ".json", j.dump(2) + "\n");
    }
    writeResult(out, j, curve, curveText);
    std::cerr << "fit: " << model << (report.converged ? " converged" : " did not converge: " + report.message)
              << " (" << report.points << " points, chi2/dof " << report.chi2PerDof << ") -> " << out << "\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return tapsim::runMain("fit", [&] {
        tapsim::CommandLine cli(argc, argv, help, {"error"});
        if (!cli.positional().empty() && cli.positional().front() == "mlf") return runMlf(cli);
        if (!cli.positional().empty() && cli.positional().front() == "param") return runParam(cli);
        if (!cli.positional().empty())
            throw tapsim::InputError("unexpected argument \"" + cli.positional().front() + "\" (see --help)");
        return runFit(cli);
    });
}
