// budget: what one open choice does to a fitted number: the shift between
// two readings of the same runs (or of runs paired on their seeds), with its
// error from a bootstrap over runs that draws the same runs for both.
#include <algorithm>
#include <cmath>
#include <functional>
#include <fstream>
#include <iostream>
#include <iomanip>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <gsl/gsl_rng.h>

#include "AtomicFile.h"
#include "Cli.h"
#include "DataInput.h"
#include "Errors.h"
#include "Drift.h"
#include "Laws.h"
#include "Statistics.h"
#include "Store.h"
#include "Tables.h"

namespace {
const char* kAbout = R"(Each reading is a TSV of per-run points (collect, without --mean: columns
run, X, Y), fitted as `fit` fits it (the mean over runs weighted by its
standard error) over its own range of X. The two readings must hold the same
runs (by the run column: the same run files, or runs paired on their seeds,
whose run indices agree). The shift is variant - base of each number; its
error is the standard deviation of that difference over bootstrap replicas,
each drawing runs with replacement and fitting both readings of the SAME
drawn runs, so that what the runs share cancels and what the choice does
remains.

  shift     one law (--model) fitted to one scene: every fitted or measured
            parameter; --variant-weights uniform fits the variant's mean
            curve with equal weights instead of its standard errors
  mobility  k of the mobility law (Eq. 13) through the tau and alpha of
            the Mittag-Leffler fit of each reading's rho (--base-mu and
            --variant-mu: the per-run mu(t), a column named mobility, of
            the same runs; from fit's default first X on, as `fit` fits it)
  mean      the mean of Y over runs and over the X range (--name: what Y is),
            e.g. a steady-state coordination number
  power     the power law tau = K xi^(-gamma/2) (Eq. 9) through the
            Mittag-Leffler tau of several scenes (--scene XI:BASE:VARIANT, xi
            as the figures give it, in percent), weighted by the bootstrap
            errors of the base readings' tau (as Fig. 2 is; --variant-weights
            covariance weights the variant by the covariance errors of its
            fits to all runs instead); each scene's runs are drawn on their own

  store     the store of results (figures/budget.mk; stages/budget/Store.h):
            `store list PLAN --state current|older|compute` the planned
            results in that state, one a line (what Make reads);
            `store status PLAN --store DIR` what is stored, for a reader;
            `store put PLAN WORK.tsv RESULT` stores a result under its key
            and code (--recompute code: an older result is to compute)
  table     the table of shifts from stored results (--row
            NUMBER|CHOICE|KIND|QUANTITY|SHIFT.tsv|OWN.tsv; each choice's
            label from --choices DIR/<choice>.json or budget's options)
  holds     what holds of each number under the choices, from that table

--variant-to-plateau ends the variant's fit at its plateau, the end of its
fast rise (fit/Drift.h: plateauOf of its runs) instead of --variant-to
(shift, mobility).

--variant-rho-0 free fits the variant's rho_0 instead of holding it at the
mean over runs at t = 0, --variant-rho-inf steady holds its rho_inf at the
mean over the last fifth of the taps instead of fitting it (shift, mobility,
power: the relaxation law's levels, fit --help).

Writes OUT.tsv (whole, then renamed): quantity, base, variant, shift,
shift_error, replicas (the paired replicas in which both fits converged; a
number neither reading could fit is NaN), base_error (the standard deviation
of the base's number over the same replicas: its own bootstrap error, against
which a shift is judged).
)";
const char* kExit = R"(Exit status: 0 done (also when a fit did not converge: its numbers are NaN);
2 bad input (the message names the file, column or option).
)";

using tapsim::DataPoint;
using tapsim::FitReport;

// One reading: its points, the range of X its fit uses and how the
// relaxation laws take its levels rho_0 and rho_inf (fit/Laws.h).
struct Reading {
    std::string file;
    double from = 0, to = 1e300;
    std::map<std::string, std::vector<DataPoint>> runs;  // points by run name
    tapsim::Level rho0 = tapsim::FitOptions{}.rho0, rhoInf = tapsim::FitOptions{}.rhoInf;
};

struct Scene {
    double xi = 0;  // power only
    Reading base, variant;
    std::vector<std::string> names;  // the runs, shared by both readings
};

// A number for a table or a message: NaN, or up to 10 significant digits.
std::string number(double x) {
    if (!std::isfinite(x)) return "NaN";
    std::ostringstream s;
    s << std::setprecision(10) << x;
    return s.str();
}

Reading readReading(const std::string& file, const std::string& x, const std::string& y, double from, double to) {
    Reading r{file, from, to, {}};
    bool inRange = false;
    for (auto& p : tapsim::readTsvPoints(file, {x, y, std::string("run"), std::nullopt})) {
        inRange = inRange || (p.x >= from && p.x <= to);
        r.runs[p.run].push_back(p);
    }
    if (r.runs.size() < 2)
        throw tapsim::InputError(file + ": holds " + std::to_string(r.runs.size()) +
                                 " run(s); the paired bootstrap needs at least 2");
    if (!inRange)
        throw tapsim::InputError(file + ": no point with " + x + " in the reading's range (" +
                                 (to < 1e300 ? "[" + number(from) + ", " + number(to) + "]" : x + " >= " + number(from)) +
                                 ": options --base-from/--base-to or --variant-from/--variant-to)");
    return r;
}

// Whether two readings are one: the same file over the same range (a
// number's own error, the base against itself, then fits each draw once).
bool sameReading(const Reading& a, const Reading& b) {
    return a.file == b.file && a.from == b.from && a.to == b.to && a.rho0 == b.rho0 && a.rhoInf == b.rhoInf;
}

// InputError unless `other` holds exactly the runs of `reading`.
void checkSameRuns(const Reading& reading, const Reading& other) {
    for (const auto& [name, pts] : reading.runs)
        if (!other.runs.count(name))
            throw tapsim::InputError(other.file + ": has no run \"" + name + "\", which " + reading.file +
                                     " has: the readings must hold the same runs (paired on their seeds)");
    if (other.runs.size() != reading.runs.size())
        throw tapsim::InputError(other.file + ": holds runs that " + reading.file +
                                 " does not: the readings must hold the same runs");
}

// The plateau of a reading's runs (fit/Drift.h), its tap: where its fast rise ends.
double plateauTap(const Reading& r) {
    std::vector<std::vector<tapsim::Sample>> runs;
    int taps = 0;
    for (const auto& [name, pts] : r.runs) {
        runs.emplace_back();
        for (const auto& p : pts) {
            runs.back().push_back({static_cast<int>(p.x), p.y});
            taps = std::max(taps, static_cast<int>(p.x));
        }
    }
    try {
        return tapsim::plateauOf(runs, taps).tap;
    } catch (const std::invalid_argument& e) {
        throw tapsim::InputError(r.file + ": no plateau: " + e.what());
    }
}

Scene pairedScene(Reading base, Reading variant) {
    checkSameRuns(base, variant);
    Scene s{0, std::move(base), std::move(variant), {}};
    for (const auto& [name, pts] : s.base.runs) s.names.push_back(name);
    return s;
}

// The points of a reading's runs `chosen` (indices into names; a run drawn
// twice counts twice, under its own name).
std::vector<DataPoint> pointsOf(const Reading& r, const std::vector<std::string>& names,
                                const std::vector<std::size_t>& chosen) {
    std::vector<DataPoint> points;
    for (std::size_t k = 0; k < chosen.size(); ++k)
        for (DataPoint p : r.runs.at(names[chosen[k]])) {
            p.run = std::to_string(k);
            points.push_back(p);
        }
    return points;
}

// The mean curve of points as one unnamed run without errors: `fit` then
// weights every X equally.
std::vector<DataPoint> uniformlyWeighted(const std::vector<DataPoint>& points) {
    std::map<double, std::pair<double, int>> sums;
    for (const auto& p : points) {
        sums[p.x].first += p.y;
        ++sums[p.x].second;
    }
    std::vector<DataPoint> mean;
    for (const auto& [x, s] : sums) mean.push_back({"", x, s.first / s.second, std::nullopt});
    return mean;
}

enum class Weights { standardError, uniform };

// The fit of a reading to the runs `chosen`, as `fit` makes it (weighted by
// the standard error of the mean over runs, or uniformly), without its own
// bootstrap; `options` gives what the law needs besides (mobility: tau, alpha).
// A replica's fit starts from `reference`, the reading's fit to all runs, as
// `fit`'s own bootstrap replicas start from it.
FitReport fitReading(const std::string& model, const Reading& r, const std::vector<std::string>& names,
                     const std::vector<std::size_t>& chosen, Weights weights = Weights::standardError,
                     tapsim::FitOptions o = {}, const FitReport* reference = nullptr) {
    const auto points = pointsOf(r, names, chosen);
    const auto& weighted = weights == Weights::uniform ? uniformlyWeighted(points) : points;
    o.xMin = r.from;
    o.xMax = r.to;
    o.rho0 = r.rho0;
    o.rhoInf = r.rhoInf;
    o.bootstrapReplicas = 0;
    return reference ? tapsim::fitReplica(model, weighted, o, *reference) : tapsim::fitLaw(model, weighted, o);
}

std::vector<std::size_t> allRuns(const Scene& s) {
    std::vector<std::size_t> v(s.names.size());
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = k;
    return v;
}

// The numbers a pair of fits gives: name -> (base, variant).
using Numbers = std::map<std::string, std::pair<double, double>>;

double valueOf(const FitReport& r, const std::string& name) {
    return r.converged ? r.parameter(name).value : NAN;
}

// Free parameters of the fits of one scene.
Numbers lawNumbers(const FitReport& base, const FitReport& variant, const std::vector<std::string>& names) {
    Numbers n;
    for (const auto& name : names) n[name] = {valueOf(base, name), valueOf(variant, name)};
    return n;
}

// K and gamma of tau(xi) through the scenes' tau, weighted by sigma.
std::pair<double, double> powerLaw(const std::vector<double>& xi, const std::vector<double>& tau,
                                   const std::vector<double>& sigma) {
    std::vector<DataPoint> pts;
    for (std::size_t k = 0; k < xi.size(); ++k)
        if (std::isfinite(tau[k]) && std::isfinite(sigma[k]) && sigma[k] > 0)
            pts.push_back({"", xi[k], tau[k], sigma[k]});
    if (pts.size() < 3) return {NAN, NAN};
    tapsim::FitOptions o;
    o.bootstrapReplicas = 0;
    const FitReport r = tapsim::fitLaw("power", pts, o);
    return {valueOf(r, "K"), valueOf(r, "gamma")};
}

// Draws of one replica: per scene, as many runs as it has, with replacement.
struct Draws {
    explicit Draws(std::uint64_t seed) : rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free) {
        gsl_rng_set(rng.get(), static_cast<unsigned long>(seed));
    }
    std::vector<std::size_t> draw(std::size_t n) {
        std::vector<std::size_t> v(n);
        for (auto& k : v) k = gsl_rng_uniform_int(rng.get(), n);
        return v;
    }
    std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng;
};

struct Row {
    double base = NAN, variant = NAN, error = NAN, baseError = NAN;
    int replicas = 0;
};


void writeRows(const std::string& out, const std::map<std::string, Row>& rows, const std::vector<std::string>& order) {
    std::ostringstream tsv;
    tsv << "quantity\tbase\tvariant\tshift\tshift_error\treplicas\tbase_error\n";
    for (const auto& name : order) {
        const Row& r = rows.at(name);
        tsv << name << "\t" << number(r.base) << "\t" << number(r.variant) << "\t" << number(r.variant - r.base) << "\t"
            << number(r.error) << "\t" << r.replicas << "\t" << number(r.baseError) << "\n";
    }
    tapsim::writeFileAtomically(out, tsv.str());
}

// The shifts' errors: the standard deviation over replicas of each number's
// variant - base, counting the replicas where both are finite; and the base's
// own, over the replicas where it is finite.
void addErrors(std::map<std::string, Row>& rows, const std::vector<Numbers>& replicas) {
    for (auto& [name, row] : rows) {
        std::vector<double> d, base;
        for (const auto& n : replicas) {
            const auto [b, v] = n.at(name);
            if (std::isfinite(b)) base.push_back(b);
            if (std::isfinite(b) && std::isfinite(v)) d.push_back(v - b);
        }
        row.replicas = static_cast<int>(d.size());
        row.error = tapsim::standardDeviation(d);
        row.baseError = tapsim::standardDeviation(base);
    }
}

std::map<std::string, Row> rowsOf(const Numbers& reference) {
    std::map<std::string, Row> rows;
    for (const auto& [name, bv] : reference) rows[name] = Row{bv.first, bv.second, NAN, NAN, 0};
    return rows;
}

// The shifts of the numbers of all n runs (`reference`), with their errors
// over paired bootstrap replicas of the numbers `evaluate` gives (each a draw
// of n runs with replacement, given to both readings).
int pairedShift(std::size_t n, const Numbers& reference,
                const std::function<Numbers(const std::vector<std::size_t>&)>& evaluate,
                const std::vector<std::string>& order, int replicas, std::uint64_t seed, const std::string& out) {
    auto rows = rowsOf(reference);
    std::vector<Numbers> samples;
    Draws draws(seed);
    for (int b = 0; b < replicas; ++b) samples.push_back(evaluate(draws.draw(n)));
    addErrors(rows, samples);
    writeRows(out, rows, order);
    return 0;
}

int shift(const std::string& model, const Scene& s, Weights variantWeights, int replicas, std::uint64_t seed,
          const std::string& out) {
    const auto all = allRuns(s);
    const FitReport base = fitReading(model, s.base, s.names, all),
                    variant = fitReading(model, s.variant, s.names, all, variantWeights);
    std::vector<std::string> names;
    for (const auto& r : {base, variant})
        for (const auto& p : r.parameters)
            if (std::find(names.begin(), names.end(), p.name) == names.end()) names.push_back(p.name);
    if (names.empty())
        throw tapsim::InputError("neither reading could be fitted (" + s.base.file + ": " + base.message + "; " +
                                 s.variant.file + ": " + variant.message + ")");
    const bool same = sameReading(s.base, s.variant) && variantWeights == Weights::standardError;
    return pairedShift(
        s.names.size(), lawNumbers(base, variant, names),
        [&](const std::vector<std::size_t>& chosen) {
            const FitReport b = fitReading(model, s.base, s.names, chosen, Weights::standardError, {}, &base);
            return lawNumbers(
                b, same ? b : fitReading(model, s.variant, s.names, chosen, variantWeights, {}, &variant), names);
        },
        names, replicas, seed, out);
}

// k of Eq. 13 for one reading of the runs `chosen`: the mobility law through
// its mu with the tau and alpha of `ml`, the Mittag-Leffler fit of its rho to
// those runs (NaN if either fails).
double mobilityK(const FitReport& ml, const Reading& mu, const std::vector<std::string>& names,
                 const std::vector<std::size_t>& chosen) {
    if (!ml.converged) return NAN;
    tapsim::FitOptions o;
    o.tau = ml.parameter("tau").value;
    o.alpha = ml.parameter("alpha").value;
    return valueOf(fitReading("mobility", mu, names, chosen, Weights::standardError, o), "k");
}

int mobility(const Scene& s, const Reading& baseMu, const Reading& variantMu, int replicas, std::uint64_t seed,
             const std::string& out) {
    checkSameRuns(s.base, baseMu);
    checkSameRuns(s.variant, variantMu);
    const auto all = allRuns(s);
    const std::string ml = "mittag-leffler";
    const FitReport base = fitReading(ml, s.base, s.names, all), variant = fitReading(ml, s.variant, s.names, all);
    const bool same = sameReading(s.base, s.variant) && sameReading(baseMu, variantMu);
    const double kBase = mobilityK(base, baseMu, s.names, all);
    return pairedShift(
        s.names.size(), Numbers{{"k", {kBase, same ? kBase : mobilityK(variant, variantMu, s.names, all)}}},
        [&](const std::vector<std::size_t>& chosen) {
            const auto fit = [&](const Reading& rho, const FitReport& reference) {
                return fitReading(ml, rho, s.names, chosen, Weights::standardError, {}, &reference);
            };
            const double k = mobilityK(fit(s.base, base), baseMu, s.names, chosen);
            return Numbers{{"k", {k, same ? k : mobilityK(fit(s.variant, variant), variantMu, s.names, chosen)}}};
        },
        {"k"}, replicas, seed, out);
}

// The mean of a reading's points over its X range, for the runs `chosen`.
double meanOf(const Reading& r, const std::vector<std::string>& names, const std::vector<std::size_t>& chosen) {
    double sum = 0;
    std::size_t n = 0;
    for (const auto& p : pointsOf(r, names, chosen))
        if (p.x >= r.from && p.x <= r.to) {
            sum += p.y;
            ++n;
        }
    return n ? sum / static_cast<double>(n) : NAN;
}

int mean(const std::string& name, const Scene& s, int replicas, std::uint64_t seed, const std::string& out) {
    const auto all = allRuns(s);
    for (const Reading* r : {&s.base, &s.variant})
        if (!std::isfinite(meanOf(*r, s.names, all)))
            throw tapsim::InputError(r->file + ": no points in its X range");
    const auto means = [&](const std::vector<std::size_t>& chosen) {
        return Numbers{{name, {meanOf(s.base, s.names, chosen), meanOf(s.variant, s.names, chosen)}}};
    };
    return pairedShift(s.names.size(), means(all), means, {name}, replicas, seed, out);
}

int power(const std::vector<Scene>& scenes, bool covarianceWeights, int replicas, std::uint64_t seed,
          const std::string& out) {
    const std::string ml = "mittag-leffler";
    std::vector<double> xi;
    for (const auto& s : scenes) xi.push_back(s.xi);
    // every scene's fits to all runs (base, variant), and the replicas' fits
    // started from them
    std::vector<std::pair<FitReport, FitReport>> fits;
    for (const auto& s : scenes) {
        const auto all = allRuns(s);
        const FitReport b = fitReading(ml, s.base, s.names, all);
        fits.emplace_back(b, sameReading(s.base, s.variant) ? b : fitReading(ml, s.variant, s.names, all));
    }
    using Taus = std::pair<std::vector<double>, std::vector<double>>;
    Taus reference;
    for (const auto& [b, v] : fits) {
        reference.first.push_back(valueOf(b, "tau"));
        reference.second.push_back(valueOf(v, "tau"));
    }
    std::vector<Taus> sampled;
    Draws draws(seed);
    for (int r = 0; r < replicas; ++r) {
        Taus t;
        for (std::size_t k = 0; k < scenes.size(); ++k) {
            const auto chosen = draws.draw(scenes[k].names.size());
            const auto tau = [&](const Reading& reading, const FitReport& from) {
                return valueOf(fitReading(ml, reading, scenes[k].names, chosen, Weights::standardError, {}, &from),
                               "tau");
            };
            t.first.push_back(tau(scenes[k].base, fits[k].first));
            t.second.push_back(sameReading(scenes[k].base, scenes[k].variant) ? t.first.back()
                                                                              : tau(scenes[k].variant, fits[k].second));
        }
        sampled.push_back(t);
    }
    // the weights: the bootstrap error of each scene's base tau (Fig. 2's)
    std::vector<double> sigma(scenes.size(), NAN);
    for (std::size_t k = 0; k < scenes.size(); ++k) {
        std::vector<double> v;
        for (const auto& t : sampled)
            if (std::isfinite(t.first[k])) v.push_back(t.first[k]);
        sigma[k] = tapsim::standardDeviation(v);
    }
    // the variant's weights: the same, or the covariance errors of its fits to all runs
    std::vector<double> variantSigma = sigma;
    if (covarianceWeights)
        for (std::size_t k = 0; k < scenes.size(); ++k) {
            const FitReport& r = fits[k].second;
            variantSigma[k] = r.converged ? r.parameter("tau").error : NAN;
        }
    const auto numbers = [&](const Taus& t) {
        const auto b = powerLaw(xi, t.first, sigma), v = powerLaw(xi, t.second, variantSigma);
        return Numbers{{"K", {b.first, v.first}}, {"gamma", {b.second, v.second}}};
    };
    auto rows = rowsOf(numbers(reference));
    std::vector<Numbers> samples;
    for (const auto& t : sampled) samples.push_back(numbers(t));
    addErrors(rows, samples);
    writeRows(out, rows, {"K", "gamma"});
    return 0;
}

// XI:BASE.tsv:VARIANT.tsv
std::vector<std::string> splitColons(const std::string& text, const std::string& what) {
    std::vector<std::string> parts;
    std::stringstream in(text);
    for (std::string p; std::getline(in, p, ':');) parts.push_back(p);
    if (parts.size() != 3 || parts[1].empty() || parts[2].empty())
        throw tapsim::InputError(what + ": expected XI:BASE.tsv:VARIANT.tsv, got \"" + text + "\"");
    return parts;
}
}  // namespace

int main(int argc, char** argv) {
    return tapsim::runMain("budget", [&] {
        CLI::App app{kAbout, "budget"};
        app.footer(kExit);
        app.require_subcommand(1);
        std::string model, base, variant, out, x = "tap", y = "rho";
        std::vector<std::string> sceneArgs;
        double baseFrom = tapsim::kTransientFrom, baseTo = 1e300, variantFrom = tapsim::kTransientFrom, variantTo = 1e300;
        int replicas = 200;
        std::uint64_t seed = 1;
        std::string variantRho0 = "measured", variantRhoInf = "free";
        bool toPlateau = false;
        const auto levels = [&](CLI::App* c) {
            c->add_option("--variant-rho-0", variantRho0, "measured (default) or free: the variant's rho_0")
                ->check(CLI::IsMember({"measured", "free"}))
                ->type_name("HOW");
            c->add_option("--variant-rho-inf", variantRhoInf, "free (default) or steady: the variant's rho_inf")
                ->check(CLI::IsMember({"free", "steady"}))
                ->type_name("HOW");
        };
        // the variant reading, with its levels
        const auto variantReading = [&](const std::string& file) {
            Reading r = readReading(file, x, y, variantFrom, variantTo);
            if (toPlateau) r.to = plateauTap(r);
            r.rho0 = variantRho0 == "free" ? tapsim::Level::fitted : tapsim::Level::measured;
            r.rhoInf = variantRhoInf == "steady" ? tapsim::Level::measured : tapsim::Level::fitted;
            return r;
        };
        const auto common = [&](CLI::App* c) {
            c->add_option("--out", out, "the table to write")->type_name("OUT.tsv")->required();
            c->add_option("--x", x, "the X column (default tap)")->type_name("NAME");
            c->add_option("--y", y, "the Y column (default rho)")->type_name("NAME");
            const std::string from = " (default " + std::to_string(static_cast<int>(tapsim::kTransientFrom)) +
                                     ", fit's; mean: required)";
            tapsim::addNumber(*c, "--base-from", baseFrom, -1e300, 1e300, "the base fit's first X" + from)->type_name("X");
            tapsim::addNumber(*c, "--variant-from", variantFrom, -1e300, 1e300, "the variant fit's first X" + from)
                ->type_name("X");
            tapsim::addNumber(*c, "--base-to", baseTo, -1e300, 1e300, "the base fit's last X (default: the last)")
                ->type_name("X");
            tapsim::addNumber(*c, "--variant-to", variantTo, -1e300, 1e300,
                              "the variant fit's last X (default: the last)")
                ->type_name("X");
            tapsim::addInteger(*c, "--bootstrap", replicas, 2, 100000, "paired bootstrap replicas (default 200)");
            tapsim::addInteger(*c, "--seed", seed, 1, 4294967295LL,
                               "seed of the draws (default 1; GSL's mt19937 takes 32 bits and reads 0 as 4357)");
        };
        auto* shifting = app.add_subcommand("shift", "one law fitted to one scene, two readings");
        shifting->add_option("--model", model, "the law (fit --help lists them)")->type_name("NAME")->required();
        shifting->add_option("--base", base, "the base reading")->type_name("BASE.tsv")->required();
        shifting->add_option("--variant", variant, "the variant reading")->type_name("VARIANT.tsv")->required();
        std::string shiftWeights = "sem";
        shifting->add_option("--variant-weights", shiftWeights, "sem (default: the standard errors) or uniform")
            ->type_name("KIND");
        common(shifting);
        levels(shifting);
        const auto plateauFlag = [&](CLI::App* c) {
            c->add_flag("--variant-to-plateau", toPlateau, "end the variant's fit at its plateau (not with --variant-to)");
        };
        plateauFlag(shifting);
        std::string baseMu, variantMu;
        auto* mobile = app.add_subcommand("mobility", "k of Eq. 13, through each reading's Mittag-Leffler tau and alpha");
        mobile->add_option("--base", base, "the base reading of rho")->type_name("BASE.tsv")->required();
        mobile->add_option("--variant", variant, "the variant reading of rho")->type_name("VARIANT.tsv")->required();
        mobile->add_option("--base-mu", baseMu, "the base reading of mu (column mobility)")->type_name("BASE.tsv")->required();
        mobile->add_option("--variant-mu", variantMu, "the variant reading of mu (column mobility)")
            ->type_name("VARIANT.tsv")
            ->required();
        common(mobile);
        levels(mobile);
        plateauFlag(mobile);
        std::string name;
        auto* averaging = app.add_subcommand("mean", "the mean of Y over runs and the X range, two readings");
        averaging->add_option("--name", name, "what Y is (the table's quantity)")->type_name("NAME")->required();
        averaging->add_option("--base", base, "the base reading")->type_name("BASE.tsv")->required();
        averaging->add_option("--variant", variant, "the variant reading")->type_name("VARIANT.tsv")->required();
        common(averaging);
        auto* powering = app.add_subcommand("power", "the power law of tau(xi) through several scenes");
        powering->add_option("--scene", sceneArgs, "a scene: its xi (percent) and its two readings")
            ->type_name("XI:BASE.tsv:VARIANT.tsv")
            ->required();
        std::string weights = "bootstrap";
        powering->add_option("--variant-weights", weights, "bootstrap (default) or covariance")->type_name("KIND");
        common(powering);
        levels(powering);
        auto* store = app.add_subcommand("store", "the store of results: list, status, put (figures/budget.mk)");
        store->require_subcommand(1);
        std::string planFile, storeDir, work, result, state, recompute;
        const auto planOptions = [&](CLI::App* c) {
            c->add_option("PLAN", planFile, "the store's plan (figures/budget.mk writes it)")->required();
            c->add_option("--recompute", recompute, "code: a result made by older code is to compute")
                ->check(CLI::IsMember({"", "code"}))
                ->type_name("WHAT");
        };
        auto* listing = store->add_subcommand("list", "the planned results in one state, one a line");
        planOptions(listing);
        listing->add_option("--state", state, "current, older or compute")
            ->check(CLI::IsMember({"current", "older", "compute"}))
            ->required();
        auto* status = store->add_subcommand("status", "what is stored, and what is not");
        planOptions(status);
        status->add_option("--store", storeDir, "the store's folder (its files that no result is planned for are listed)")
            ->type_name("DIR")
            ->required();
        auto* putting = store->add_subcommand("put", "store a result as its command wrote it, under its key and code");
        putting->add_option("PLAN", planFile, "the store's plan")->required();
        putting->add_option("WORK", work, "the result as its command wrote it")->required();
        putting->add_option("RESULT", result, "the stored file (a result the plan holds)")->required();
        std::string choicesDir, table;
        std::vector<std::string> rowArgs;
        auto* tabling = app.add_subcommand("table", "the table of shifts, from the stored results");
        tabling->add_option("--row", rowArgs, "a row: the number, choice, kind, quantity, shift and own reading")
            ->type_name("NUMBER|CHOICE|KIND|QUANTITY|SHIFT.tsv|OWN.tsv")
            ->required();
        tabling->add_option("--choices", choicesDir, "the choices' files (their labels)")->type_name("DIR")->required();
        tabling->add_option("--out", out, "the table to write")->type_name("OUT.tsv")->required();
        auto* holding = app.add_subcommand("holds", "what holds of each number under the choices");
        holding->add_option("TABLE", table, "the table of shifts (budget table)")->required();
        holding->add_option("--out", out, "the table to write")->type_name("OUT.tsv")->required();
        tapsim::parseOptions(app, argc, argv);
        if (tabling->parsed()) {
            std::vector<tapsim::budget::TableRow> rows;
            std::vector<std::string> inputs;
            for (const auto& a : rowArgs) {
                rows.push_back(tapsim::budget::parseTableRow(a, "option --row"));
                inputs.insert(inputs.end(), {rows.back().shiftFile, rows.back().ownFile});
            }
            tapsim::checkOutput("--out", out, inputs);
            tapsim::writeFileAtomically(out, tapsim::budget::shiftTable(rows, choicesDir));
            return 0;
        }
        if (holding->parsed()) {
            tapsim::checkOutput("--out", out, {table});
            tapsim::writeFileAtomically(out, tapsim::budget::holdsTable(tapsim::readWholeFile(table), table));
            return 0;
        }
        if (store->parsed()) {
            namespace b = tapsim::budget;
            const auto plan = b::readStorePlan(planFile);
            if (putting->parsed()) {
                tapsim::checkOutput("RESULT", result, {work, planFile});
                b::storeResult(b::plannedResult(plan, result, planFile), plan.folders, work);
            } else if (listing->parsed()) {
                std::cout << b::resultsIn(plan, state == "current" ? b::StoredState::current
                                                : state == "older" ? b::StoredState::older
                                                                   : b::StoredState::toCompute,
                                          recompute == "code");
            } else {
                std::cout << b::storeStatus(plan, storeDir, recompute == "code");
            }
            return 0;
        }
        if (baseTo < baseFrom) throw tapsim::InputError("options --base-from and --base-to: an empty range of X");
        if (variantTo < variantFrom)
            throw tapsim::InputError("options --variant-from and --variant-to: an empty range of X");
        for (auto* c : {shifting, mobile})
            if (c->parsed() && toPlateau && c->count("--variant-to") > 0)
                throw tapsim::InputError("options --variant-to and --variant-to-plateau: give one end of the variant's fit");
        std::vector<std::vector<std::string>> sceneParts;  // power: XI, BASE, VARIANT
        std::vector<std::string> inputs = {base, variant, baseMu, variantMu};
        for (const auto& a : sceneArgs) {
            sceneParts.push_back(splitColons(a, "option --scene"));
            inputs.insert(inputs.end(), {sceneParts.back()[1], sceneParts.back()[2]});
        }
        tapsim::checkOutput("--out", out, inputs);
        if (shifting->parsed()) {
            bool known = false;
            for (const auto& n : tapsim::lawNames()) known = known || n == model;
            if (!known || model == "mobility")
                throw tapsim::InputError("option --model: expected a law fit --help lists (but mobility, which needs "
                                         "tau and alpha given), got \"" + model + "\"");
            if (shiftWeights != "sem" && shiftWeights != "uniform")
                throw tapsim::InputError("option --variant-weights: expected sem or uniform, got \"" + shiftWeights + "\"");
            return shift(model, pairedScene(readReading(base, x, y, baseFrom, baseTo), variantReading(variant)),
                         shiftWeights == "uniform" ? Weights::uniform : Weights::standardError, replicas, seed, out);
        }
        if (mobile->parsed())
            return mobility(pairedScene(readReading(base, x, y, baseFrom, baseTo), variantReading(variant)),
                            readReading(baseMu, x, "mobility", tapsim::kTransientFrom, 1e300),
                            readReading(variantMu, x, "mobility", tapsim::kTransientFrom, 1e300), replicas, seed, out);
        if (averaging->parsed()) {
            for (const char* option : {"--base-from", "--variant-from"})
                if (averaging->count(option) == 0)
                    throw tapsim::InputError(std::string("budget mean: ") + option + " is required (the mean's X range)");
            if (name.empty() || name.find_first_of("\t\n") != std::string::npos)
                throw tapsim::InputError("option --name: expected a name without tabs or newlines, got \"" + name + "\"");
            return mean(name,
                        pairedScene(readReading(base, x, y, baseFrom, baseTo),
                                    readReading(variant, x, y, variantFrom, variantTo)),
                        replicas, seed, out);
        }
        std::vector<Scene> scenes;
        for (std::size_t k = 0; k < sceneArgs.size(); ++k) {
            const auto& a = sceneArgs[k];
            const auto& p = sceneParts[k];
            Scene s = pairedScene(readReading(p[1], x, y, baseFrom, baseTo), variantReading(p[2]));
            s.xi = tapsim::parseNumber(p[0], "option --scene " + a + ": XI (percent)", 1e-12, 100);
            for (const auto& other : scenes)
                if (other.xi == s.xi)
                    throw tapsim::InputError("option --scene " + a + ": xi " + p[0] +
                                             " is given twice; the power law needs one scene per xi");
            scenes.push_back(std::move(s));
        }
        if (scenes.size() < 3) throw tapsim::InputError("option --scene: the power law needs at least 3 scenes");
        if (weights != "bootstrap" && weights != "covariance")
            throw tapsim::InputError("option --variant-weights: expected bootstrap or covariance, got \"" + weights + "\"");
        return power(scenes, weights == "covariance", replicas, seed, out);
    });
}
