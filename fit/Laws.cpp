#include "Laws.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
#include <stdexcept>
#include <variant>

#include <gsl/gsl_rng.h>

#include "Drift.h"
#include "LeastSquares.h"
#include "MittagLeffler.h"
#include "Statistics.h"

namespace tapsim {

namespace {

// The mean curve that is fitted: one point per distinct x.
struct Curve {
    std::vector<double> x, y, sigma;
    std::string weights;
    int runs = 0;
};

Curve meanCurve(const std::vector<DataPoint>& points) {
    Curve c;
    std::map<std::string, int> runs;
    std::map<double, std::vector<const DataPoint*>> byX;
    for (const auto& p : points) {
        runs[p.run] = 1;
        byX[p.x].push_back(&p);
    }
    c.runs = static_cast<int>(runs.size());
    const bool severalRuns = c.runs >= 2;
    bool sigmaColumn = !points.empty() && points.front().sigma.has_value();
    bool semUsable = severalRuns;
    for (const auto& [x, group] : byX) {
        std::vector<double> ys;
        for (const auto* p : group) ys.push_back(p->y);
        const Estimate mean = meanWithError(ys);
        c.x.push_back(x);
        c.y.push_back(mean.value);
        if (severalRuns) {
            // (an x of one run has no error, NaN: the fit is then unweighted)
            if (!(mean.error > 0.0)) semUsable = false;
            c.sigma.push_back(mean.error);
        } else if (sigmaColumn) {
            c.sigma.push_back(group.size() == 1 ? *group.front()->sigma : 0.0);
            if (group.size() != 1 || !(*group.front()->sigma > 0.0)) sigmaColumn = false;
        }
    }
    if (severalRuns && semUsable) {
        c.weights = "standard error of the mean over runs";
    } else if (!severalRuns && sigmaColumn) {
        c.weights = "sigma column";
    } else {
        c.weights = severalRuns ? "none (some x has fewer than 2 runs or zero scatter)" : "none";
        c.sigma.assign(c.x.size(), 1.0);
    }
    return c;
}

double cpuNow() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

FitReport failed(FitReport r, const std::string& why) {
    r.converged = false;
    r.message = why;
    return r;
}

void copyStatistics(const LeastSquaresResult& ls, FitReport& r) {
    r.chi2 = ls.chi2;
    r.dof = std::max(ls.dof, 0);  // (fewer points than parameters: the message says so)
    r.chi2PerDof = ls.dof > 0 ? ls.chi2 / ls.dof : 0.0;
    r.iterations = ls.iterations;
    r.converged = ls.converged;
    r.message = ls.message;
}

// Physical parameters p = g(q) of internal ones q, with dg/dq diagonal:
// cov_p = D cov_q D.
void setParameters(FitReport& r, const std::vector<std::string>& names,
                   const std::vector<std::string>& units, const std::vector<double>& values,
                   const std::vector<double>& jacobianDiagonal, const LeastSquaresResult& ls) {
    const std::size_t n = names.size();
    r.covarianceOrder = names;
    r.covariance.assign(n, std::vector<double>(n, 0.0));
    for (std::size_t i = 0; i < n; ++i) {
        FittedParameter p;
        p.name = names[i];
        p.unit = units[i];
        p.value = values[i];
        if (!ls.covariance.empty()) {
            for (std::size_t j = 0; j < n; ++j)
                r.covariance[i][j] = jacobianDiagonal[i] * ls.covariance[i][j] * jacobianDiagonal[j];
            p.error = std::sqrt(r.covariance[i][i]);
        }
        r.parameters.push_back(p);
    }
}

// ---- rho(t) = rho_inf - (rho_inf - rho_0) K(t; tau, shape) ----------------

// The relaxation kernels: Mittag-Leffler E_alpha[-(t/tau)^alpha] and the
// stretched exponential exp[-(t/tau)^beta]. Internal shape parameter theta:
// alpha = alphaMin + (alphaMax - alphaMin) / (1 + e^-theta), beta = e^theta.
// alphaMax < 1: a fit running to the exponential law stops at alphaMax
// (beyond alphaAtOne it is then refitted with alpha = 1) instead of walking
// into alpha -> 1, where E_alpha is costly to evaluate and its alpha column
// of the Jacobian vanishes.
constexpr double alphaMin = 0.02;
constexpr double alphaMax = 0.9999;
constexpr double alphaAtOne = 0.9995;  // above: refit with alpha = 1 (exponential law)
// Relative tolerance of the Mittag-Leffler evaluations inside fits. An error
// of 1e-7 in the kernel moves rho by (rho_inf - rho_0) 1e-7 ~ 1e-8, four
// orders below the standard error of a mean rho(t) (~1e-4 with 80 runs).
// 1e-10 gave the same fitted tau, alpha, rho_inf to 6 digits on every
// quick-scale scene at 30-300 times the cost (the adaptive real integral
// for alpha > 0.9 at large (t/tau)^alpha).
constexpr double kFitTolerance = 1e-7;

struct Kernel {
    double value, dLogTau, dShape;  // K, dK/dlog(tau), dK/dshape
};

double shapeOf(bool mittagLeffler, double theta) {
    return mittagLeffler ? alphaMin + (alphaMax - alphaMin) / (1.0 + std::exp(-theta)) : std::exp(theta);
}
double shapeDerivative(bool mittagLeffler, double theta) {
    if (!mittagLeffler) return std::exp(theta);
    const double s = 1.0 / (1.0 + std::exp(-theta));
    return (alphaMax - alphaMin) * s * (1.0 - s);
}
double thetaOf(bool mittagLeffler, double shape) {
    if (!mittagLeffler) return std::log(shape);
    const double s = (std::min(shape, 0.5 * (alphaAtOne + alphaMax)) - alphaMin) / (alphaMax - alphaMin);
    return std::log(s / (1.0 - s));
}

Kernel kernel(const MittagLeffler* ml, double shape, double t, double logTau) {
    if (t <= 0.0) return {1.0, 0.0, 0.0};
    const double logRatio = std::log(t) - logTau;
    const double u = std::exp(shape * logRatio);  // (t/tau)^shape
    if (ml) {
        const MittagLefflerDerivatives d = ml->withDerivatives(-u);
        return {d.value, d.dz * shape * u, d.dalpha - d.dz * u * logRatio};
    }
    const double e = std::exp(-u);
    return {e, e * shape * u, -e * u * logRatio};
}

// The levels of a relaxation law read off the data (Level::measured).
struct Levels {
    std::optional<Estimate> rhoInf, rho0;  // nullopt: fitted
};

// The mean over runs of each run's mean y over x in [first, last], with its
// standard error over runs (fit/Statistics.h); nullopt when no run has a point there.
std::optional<Estimate> meanOverRuns(const std::vector<DataPoint>& points, double first, double last) {
    std::map<std::string, std::pair<double, int>> runs;
    for (const auto& p : points)
        if (p.x >= first && p.x <= last) {
            runs[p.run].first += p.y;
            ++runs[p.run].second;
        }
    if (runs.empty()) return std::nullopt;
    std::vector<double> means;
    for (const auto& [run, s] : runs) means.push_back(s.first / s.second);
    const Estimate e = meanWithError(means);
    return e;
}

int lastTap(const std::vector<DataPoint>& points) {
    double last = -1e300;
    for (const auto& p : points) last = std::max(last, p.x);
    return static_cast<int>(std::floor(last));
}

}  // namespace

Estimate steadyLevel(const std::vector<DataPoint>& points) {
    const TapWindow w = steadyState(lastTap(points));
    const auto level = meanOverRuns(points, w.first, w.last);
    return level.value_or(Estimate{});
}

namespace {

// The measured levels of `points` (all of the runs' points, not only the fit
// range), or why one cannot be measured.
std::variant<Levels, std::string> measureLevels(const std::vector<DataPoint>& points, const FitOptions& o) {
    Levels l;
    if (o.rho0 == Level::measured) {
        l.rho0 = meanOverRuns(points, 0.0, 0.0);
        if (!l.rho0)
            return std::string("rho_0 is measured at t = 0 (Eq. 6: the initial packing fraction), but the data have "
                               "no point at t = 0; give them, or fit rho_0 freely");
    }
    if (o.rhoInf == Level::measured) {
        const Estimate e = steadyLevel(points);
        if (!std::isfinite(e.value) || lastTap(points) < 5)
            return std::string("rho_inf is measured over the steady state (the last fifth of the taps), but the "
                               "data have too few taps for one");
        l.rhoInf = e;
    }
    return l;
}

// The fit of rho(t) = rho_inf - (rho_inf - rho_0) K(t) with the levels that
// `levels` measures held fixed and the shape fixed where given. Internal
// parameters, the free ones of (rho_inf, rho_0, log tau, theta) in that order.
FitReport fitRelaxation(bool mittagLeffler, const Curve& c, const Levels& levels, std::optional<double> fixedShape,
                        const std::vector<double>* start) {
    FitReport r;
    const std::string shapeName = mittagLeffler ? "alpha" : "beta";
    const std::size_t m = c.x.size();
    const bool freeInf = !levels.rhoInf, free0 = !levels.rho0, freeShape = !fixedShape;
    // where each internal parameter sits in q (or none)
    const int iInf = freeInf ? 0 : -1, i0 = free0 ? iInf + 1 : -1, iTau = std::max(iInf, i0) + 1,
              iShape = freeShape ? iTau + 1 : -1;
    NonlinearProblem prob;
    prob.points = m;
    prob.residuals = [&](const std::vector<double>& q, std::vector<double>& res, std::vector<double>* jac) {
        const double rhoInf = freeInf ? q[iInf] : levels.rhoInf->value;
        const double rho0 = free0 ? q[i0] : levels.rho0->value;
        const double logTau = q[iTau];
        const double shape = freeShape ? shapeOf(mittagLeffler, q[iShape]) : *fixedShape;
        if (!std::isfinite(shape) || !std::isfinite(logTau)) return false;
        std::unique_ptr<MittagLeffler> ml;
        // kFitTolerance (1e-7 relative, above): far below any density's noise.
        if (mittagLeffler) ml = std::make_unique<MittagLeffler>(shape, 1.0, kFitTolerance);
        const double dShape = freeShape ? shapeDerivative(mittagLeffler, q[iShape]) : 0.0;
        const double amplitude = rhoInf - rho0;
        const std::size_t n = q.size();
        for (std::size_t i = 0; i < m; ++i) {
            const Kernel k = kernel(ml.get(), shape, c.x[i], logTau);
            res[i] = (rhoInf - amplitude * k.value - c.y[i]) / c.sigma[i];
            if (!jac) continue;
            double* row = jac->data() + i * n;
            if (freeInf) row[iInf] = (1.0 - k.value) / c.sigma[i];
            if (free0) row[i0] = k.value / c.sigma[i];
            row[iTau] = -amplitude * k.dLogTau / c.sigma[i];
            if (freeShape) row[iShape] = -amplitude * k.dShape * dShape / c.sigma[i];
        }
        return true;
    };
    // Starting points: the ends of the curve, tau where it has come half way,
    // and a few shapes and tau multiples (the best converged fit is kept).
    std::vector<std::vector<double>> starts;
    if (start) {
        starts.push_back(*start);
    } else {
        const double y0 = free0 ? c.y.front() : levels.rho0->value, y1 = freeInf ? c.y.back() : levels.rhoInf->value;
        double tauHalf = std::sqrt(std::max(c.x.front(), 1e-3) * c.x.back());
        for (std::size_t i = 0; i < m; ++i)
            if ((c.y[i] - y0) * (y1 - y0) >= 0.5 * (y1 - y0) * (y1 - y0)) {
                tauHalf = std::max(c.x[i], 1e-3);
                break;
            }
        for (double shape : freeShape ? std::vector<double>{0.3, 0.6, 0.9} : std::vector<double>{*fixedShape})
            for (double f : {0.3, 1.0, 3.0}) {
                std::vector<double> s;
                if (freeInf) s.push_back(y1);
                if (free0) s.push_back(y0);
                s.push_back(std::log(tauHalf * f));
                if (freeShape) s.push_back(thetaOf(mittagLeffler, shape));
                starts.push_back(s);
            }
    }
    LeastSquaresResult best;
    bool haveBest = false;
    for (const auto& s : starts) {
        prob.start = s;
        const LeastSquaresResult ls = nonlinearLeastSquares(prob);
        if (!haveBest || (ls.converged && (!best.converged || ls.chi2 < best.chi2)) ||
            (!best.converged && !ls.converged && ls.chi2 < best.chi2)) {
            best = ls;
            haveBest = true;
        }
    }
    copyStatistics(best, r);
    const auto& q = best.parameters;
    std::vector<std::string> names, units;
    std::vector<double> values, diag;
    auto add = [&](const char* name, const char* unit, double value, double d) {
        names.push_back(name);
        units.push_back(unit);
        values.push_back(value);
        diag.push_back(d);
    };
    if (freeInf) add("rho_inf", "1", q[iInf], 1.0);
    if (free0) add("rho_0", "1", q[i0], 1.0);
    add("tau", "taps", std::exp(q[iTau]), std::exp(q[iTau]));
    if (freeShape) add(shapeName.c_str(), "1", shapeOf(mittagLeffler, q[iShape]), shapeDerivative(mittagLeffler, q[iShape]));
    setParameters(r, names, units, values, diag, best);
    auto held = [&](const std::string& name, double value, std::optional<double> error) {
        FittedParameter p;
        p.name = name;
        p.unit = "1";
        p.value = value;
        p.fixed = true;
        p.measured = error.has_value();
        p.error = error.value_or(0.0);
        r.parameters.push_back(p);
    };
    if (!freeInf) held("rho_inf", levels.rhoInf->value, levels.rhoInf->error);
    if (!free0) held("rho_0", levels.rho0->value, levels.rho0->error);
    if (!freeShape) held(shapeName, *fixedShape, std::nullopt);
    return r;
}

// The variance of a parameter of a relaxation fit: from the covariance when
// fitted, its error squared when measured.
double varianceOf(const FitReport& r, const std::string& name) {
    const auto& p = r.parameter(name);
    if (p.measured) return std::isfinite(p.error) ? p.error * p.error : 0.0;
    const auto it = std::find(r.covarianceOrder.begin(), r.covarianceOrder.end(), name);
    const auto i = static_cast<std::size_t>(it - r.covarianceOrder.begin());
    return r.covariance[i][i];
}
double covarianceOf(const FitReport& r, const std::string& a, const std::string& b) {
    const auto ia = std::find(r.covarianceOrder.begin(), r.covarianceOrder.end(), a);
    const auto ib = std::find(r.covarianceOrder.begin(), r.covarianceOrder.end(), b);
    if (ia == r.covarianceOrder.end() || ib == r.covarianceOrder.end()) return 0.0;
    return r.covariance[static_cast<std::size_t>(ia - r.covarianceOrder.begin())]
                       [static_cast<std::size_t>(ib - r.covarianceOrder.begin())];
}

// The Mittag-Leffler or stretched-exponential fit with its checks of degenerate data.
FitReport fitRelaxationChecked(bool mittagLeffler, const Curve& c, const Levels& levels,
                               const std::vector<double>* start) {
    FitReport r = fitRelaxation(mittagLeffler, c, levels, std::nullopt, start);
    // alpha running to 1 makes its column of the Jacobian vanish, so such a
    // fit may end "singular": whether or not it converged, it is refitted as
    // the exponential law.
    if (mittagLeffler && !r.parameters.empty() && r.parameter("alpha").value > alphaAtOne) {
        const double alpha = r.parameter("alpha").value;
        r = fitRelaxation(true, c, levels, 1.0, nullptr);
        r.notes.push_back("alpha reached its upper bound 1 (" + std::to_string(alpha) +
                          "): refitted with alpha = 1, the exponential law");
    }
    if (!r.converged) {
        // A curve still far from its plateau lets tau run away (only
        // (rho_inf - rho_0) tau^-alpha is determined): say so plainly.
        if (!r.parameters.empty() && r.parameter("tau").value > 100.0 * c.x.back()) {
            char why[256];
            std::snprintf(why, sizeof why,
                          "tau ran to %.3g taps, far beyond the data (t <= %g): the curve does not approach "
                          "a steady state in the fit range; run more taps",
                          r.parameter("tau").value, c.x.back());
            return failed(r, why);
        }
        return r;
    }
    const double amplitude = r.parameter("rho_inf").value - r.parameter("rho_0").value;
    const double varAmplitude =
        varianceOf(r, "rho_inf") + varianceOf(r, "rho_0") - 2.0 * covarianceOf(r, "rho_inf", "rho_0");
    if (!(std::fabs(amplitude) > 2.0 * std::sqrt(std::max(varAmplitude, 0.0))))
        return failed(r, "no significant relaxation in the fit range: rho_inf - rho_0 = " +
                             std::to_string(amplitude) + " +- " +
                             std::to_string(std::sqrt(std::max(varAmplitude, 0.0))) +
                             "; tau and the shape are undetermined (data at steady state?)");
    if (mittagLeffler) {
        const double alpha = r.parameter("alpha").value;
        if (alpha < alphaMin + 1e-3)
            return failed(r, "alpha ran to its lower bound " + std::to_string(alphaMin) +
                                 ": the data do not follow a Mittag-Leffler law");
    }
    return r;
}

// ---- laws that are linear after a transformation ---------------------------

struct LinearData {
    std::vector<double> design, y, sigma;
    int excluded = 0;
};

FitReport fitPower(const Curve& c) {
    FitReport r;
    LinearData d;
    for (std::size_t i = 0; i < c.x.size(); ++i) {
        if (!(c.x[i] > 0.0 && c.y[i] > 0.0)) {
            ++d.excluded;
            continue;
        }
        d.design.insert(d.design.end(), {1.0, std::log(c.x[i])});
        d.y.push_back(std::log(c.y[i]));
        d.sigma.push_back(c.weights.rfind("none", 0) == 0 ? 1.0 : c.sigma[i] / c.y[i]);
    }
    r.leftOut = d.excluded;
    if (d.excluded) r.notes.push_back(std::to_string(d.excluded) + " points with x <= 0 or y <= 0 left out (log)");
    const LeastSquaresResult ls = linearLeastSquares(d.design, d.y, d.sigma, 2);
    copyStatistics(ls, r);
    const double k = std::exp(ls.parameters[0]), gamma = -2.0 * ls.parameters[1];
    setParameters(r, {"K", "gamma"}, {"taps", "1"}, {k, gamma}, {k, -2.0}, ls);
    return r;
}

FitReport fitMobility(const Curve& c, double tau, double alpha) {
    FitReport r;
    const MittagLeffler e(alpha, 0.0);
    LinearData d;
    for (std::size_t i = 0; i < c.x.size(); ++i) {
        if (!(c.x[i] > 0.0)) {
            ++d.excluded;
            continue;
        }
        d.design.push_back(-e(-std::pow(c.x[i] / tau, alpha)) / c.x[i]);
        d.y.push_back(c.y[i]);
        d.sigma.push_back(c.sigma[i]);
    }
    r.leftOut = d.excluded;
    if (d.excluded) r.notes.push_back(std::to_string(d.excluded) + " points with t <= 0 left out");
    const LeastSquaresResult ls = linearLeastSquares(d.design, d.y, d.sigma, 1);
    copyStatistics(ls, r);
    const double inverseK = ls.parameters[0];
    setParameters(r, {"k"}, {"1/(diameters)"}, {1.0 / inverseK}, {-1.0 / (inverseK * inverseK)}, ls);
    for (auto [name, value] : {std::pair{"tau", tau}, std::pair{"alpha", alpha}}) {
        FittedParameter p;
        p.name = name;
        p.unit = std::string(name) == "tau" ? "taps" : "1";
        p.value = value;
        p.fixed = true;
        r.parameters.push_back(p);
    }
    if (r.converged && !(inverseK > 2.0 * r.parameters[0].error * inverseK * inverseK))
        return failed(r, "1/k = " + std::to_string(inverseK) +
                             " is not significantly positive: the mobility does not follow Eq. 13");
    return r;
}

FitReport fitMobilityDensity(const Curve& c) {
    FitReport r;
    LinearData d;
    for (std::size_t i = 0; i < c.x.size(); ++i) {
        if (!(c.y[i] > 0.0 && c.x[i] < 1.0)) {
            ++d.excluded;
            continue;
        }
        d.design.insert(d.design.end(), {1.0, std::log(1.0 - c.x[i])});
        d.y.push_back(std::log(c.y[i]));
        d.sigma.push_back(c.weights.rfind("none", 0) == 0 ? 1.0 : c.sigma[i] / c.y[i]);
    }
    r.leftOut = d.excluded;
    if (d.excluded)
        r.notes.push_back(std::to_string(d.excluded) + " points with mu <= 0 or rho~ >= 1 left out (log)");
    const LeastSquaresResult ls = linearLeastSquares(d.design, d.y, d.sigma, 2);
    copyStatistics(ls, r);
    const double cc = std::exp(ls.parameters[0]), m = ls.parameters[1];
    setParameters(r, {"c", "m"}, {"diameters/tap", "1"}, {cc, m}, {cc, 1.0}, ls);
    FittedParameter a;
    a.name = "alpha_eff";
    a.unit = "1";
    a.value = 1.0 / (m - 1.0);
    a.error = r.parameters[1].error / ((m - 1.0) * (m - 1.0));
    r.parameters.push_back(a);
    r.notes.push_back("alpha_eff = 1/(m - 1) is derived from m (Eq. 18: m = 1 + 1/alpha), not fitted");
    return r;
}

FitReport fitTail(const Curve& c) {
    FitReport r;
    LinearData d;
    for (std::size_t i = 0; i < c.x.size(); ++i) {
        if (!(c.y[i] > 0.0)) {
            ++d.excluded;
            continue;
        }
        d.design.insert(d.design.end(), {1.0, c.x[i]});
        d.y.push_back(std::log(c.y[i]));
        d.sigma.push_back(c.weights.rfind("none", 0) == 0 ? 1.0 : c.sigma[i] / c.y[i]);
    }
    r.leftOut = d.excluded;
    if (d.excluded) r.notes.push_back(std::to_string(d.excluded) + " points with P <= 0 left out (log)");
    const LeastSquaresResult ls = linearLeastSquares(d.design, d.y, d.sigma, 2);
    copyStatistics(ls, r);
    const double amp = std::exp(ls.parameters[0]), slope = ls.parameters[1];
    setParameters(r, {"A", "v0"}, {"1", "1"}, {amp, -1.0 / slope}, {amp, 1.0 / (slope * slope)}, ls);
    if (r.converged && !(slope < -2.0 * ls.errors[1]))
        return failed(r, "the tail does not decay significantly (slope of log P = " + std::to_string(slope) +
                             " +- " + std::to_string(ls.errors[1]) + ")");
    return r;
}

// Default range of the tail fit: from where P has fallen to half its maximum,
// right of the maximum, to the end.
double tailStart(const Curve& c) {
    const auto peak = std::max_element(c.y.begin(), c.y.end());
    for (auto it = peak; it != c.y.end(); ++it)
        if (*it <= 0.5 * *peak) return c.x[static_cast<std::size_t>(it - c.y.begin())];
    return c.x.back();
}

// What one fit of a law gets: the mean curve of the fit range, the options,
// the levels measured from the same runs, and the fit to all data when this
// is a replica of it (or null).
struct LawInput {
    const Curve& curve;
    const FitOptions& options;
    const Levels& levels;
    const FitReport* reference;
};

// A relaxation law's fit; a replica starts from the reference's free
// parameters and, where the reference fixed the shape (alpha = 1), fixes it too.
FitReport fitRelaxationLaw(bool ml, const LawInput& in) {
    if (!in.reference) return fitRelaxationChecked(ml, in.curve, in.levels, nullptr);
    std::vector<double> start;
    if (!in.levels.rhoInf) start.push_back(in.reference->parameter("rho_inf").value);
    if (!in.levels.rho0) start.push_back(in.reference->parameter("rho_0").value);
    start.push_back(std::log(in.reference->parameter("tau").value));
    const auto& shape = in.reference->parameter(ml ? "alpha" : "beta");
    if (shape.fixed) return fitRelaxation(ml, in.curve, in.levels, shape.value, &start);
    start.push_back(thetaOf(ml, shape.value));
    return fitRelaxationChecked(ml, in.curve, in.levels, &start);
}

double evaluateRelaxation(bool ml, const FitReport& r, double x) {
    auto v = [&](const char* name) { return r.parameter(name).value; };
    // (t <= 0: rho_0, as the fit reads such points)
    const double shape = v(ml ? "alpha" : "beta"), u = x > 0.0 ? std::pow(x / v("tau"), shape) : 0.0;
    const double k = ml ? MittagLeffler(shape, 1.0)(-u) : std::exp(-u);
    return v("rho_inf") - (v("rho_inf") - v("rho_0")) * k;
}

double valueOf(const FitReport& r, const char* name) { return r.parameter(name).value; }

// One law: its formula and method (the report's "equation" and "method"), the
// units of x and y and of its parameters, whether its fit skips the
// transient (fitted from kTransientFrom unless a first x is given) and reads
// the levels rho_0 and rho_inf, its fit, and its curve at x.
struct Law {
    std::string name, equation, method, units;
    bool transient, relaxation;
    FitReport (*fit)(const LawInput&);
    double (*evaluate)(const FitReport&, double x);
};

const std::vector<Law>& laws() {
    static const std::vector<Law> l = {
        {"mittag-leffler", "rho(t) = rho_inf - (rho_inf - rho_0) E_alpha[-(t/tau)^alpha] (Eq. 6)",
         "nonlinear least squares (GSL multifit_nlinear, trust region LM, analytic Jacobian)",
         "t, tau in taps; rho, rho_0, rho_inf, alpha dimensionless", true, true,
         [](const LawInput& in) { return fitRelaxationLaw(true, in); },
         [](const FitReport& r, double x) { return evaluateRelaxation(true, r, x); }},
        {"stretched", "rho(t) = rho_inf - (rho_inf - rho_0) exp[-(t/tau)^beta]",
         "nonlinear least squares (GSL multifit_nlinear, trust region LM, analytic Jacobian)",
         "t, tau in taps; rho, rho_0, rho_inf, beta dimensionless", true, true,
         [](const LawInput& in) { return fitRelaxationLaw(false, in); },
         [](const FitReport& r, double x) { return evaluateRelaxation(false, r, x); }},
        {"power", "tau = K xi^(-gamma/2) (Eq. 9)", "weighted linear least squares of log tau on log xi",
         "xi in the data's unit (the figures: percent), tau and K in taps, gamma dimensionless", false, false,
         [](const LawInput& in) { return fitPower(in.curve); },
         [](const FitReport& r, double x) { return valueOf(r, "K") * std::pow(x, -0.5 * valueOf(r, "gamma")); }},
        {"mobility", "mu(t) = -(1/k) (1/t) E_{alpha,0}[-(t/tau)^alpha] (Eq. 13), tau and alpha given",
         "weighted linear least squares in 1/k", "t, tau in taps; mu in diameters per tap; k per diameter", true,
         false, [](const LawInput& in) { return fitMobility(in.curve, *in.options.tau, *in.options.alpha); },
         [](const FitReport& r, double x) {
             if (x <= 0.0) return std::nan("");  // (the fit leaves t <= 0 out)
             const double alpha = valueOf(r, "alpha");
             return -MittagLeffler(alpha, 0.0)(-std::pow(x / valueOf(r, "tau"), alpha)) / (valueOf(r, "k") * x);
         }},
        {"mobility-density", "mu = c (1 - rho~)^m, Eq. 18: m = 1 + 1/alpha",
         "weighted linear least squares of log mu on log(1 - rho~)",
         "rho~ dimensionless; mu and c in diameters per tap; m, alpha_eff dimensionless", false, false,
         [](const LawInput& in) { return fitMobilityDensity(in.curve); },
         [](const FitReport& r, double x) { return valueOf(r, "c") * std::pow(1.0 - x, valueOf(r, "m")); }},
        {"tail", "P(v) = A exp(-v/v0) for v in the tail", "weighted linear least squares of log P on v",
         "v and v0 in disk areas; P and A in the data's unit", false, false,
         [](const LawInput& in) { return fitTail(in.curve); },
         [](const FitReport& r, double x) { return valueOf(r, "A") * std::exp(-x / valueOf(r, "v0")); }},
    };
    return l;
}

}  // namespace

const FittedParameter& FitReport::parameter(const std::string& name) const {
    for (const auto& p : parameters)
        if (p.name == name) return p;
    throw std::invalid_argument("fit report has no parameter " + name);
}

const std::vector<std::string>& lawNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& l : laws()) n.push_back(l.name);
        return n;
    }();
    return names;
}

namespace {

// The law `model` names, or nullptr.
const Law* findLaw(const std::string& model) {
    for (const auto& l : laws())
        if (l.name == model) return &l;
    return nullptr;
}

// The law `model` names, after checking what it needs.
const Law& lawOf(const std::string& model, const FitOptions& options) {
    const Law* law = findLaw(model);
    if (!law) throw std::invalid_argument("unknown model " + model);
    if (model == "mobility" && !(options.tau && options.alpha))
        throw std::invalid_argument("the mobility model needs tau and alpha");
    return *law;
}

// The options with the fit range resolved on all the data: the tail's default
// start (where P has fallen to half its maximum) is found once, and every
// replica fits the same range.
FitOptions resolvedRange(const Law& law, const std::vector<DataPoint>& allPoints, FitOptions options) {
    if (law.name == "tail" && options.xMin == FitOptions{}.xMin && !allPoints.empty())
        options.xMin = tailStart(meanCurve(allPoints));
    return options;
}

// One fit of a set of points, all of its runs' points (the levels are
// measured on them; the law is fitted to those in the range): the data, or a
// bootstrap replica of it, then started from `reference`, the fit to the data.
FitReport fitOnce(const Law& law, const FitOptions& options, const std::vector<DataPoint>& all,
                  const FitReport* reference) {
    std::vector<DataPoint> pts;
    for (const auto& p : all)
        if (p.x >= options.xMin && p.x <= options.xMax) pts.push_back(p);
    const Curve c = meanCurve(pts);
    FitReport r;
    const auto levels = law.relaxation ? measureLevels(all, options) : Levels{};
    if (c.x.empty())
        r.message = "no points in the fit range";
    else if (const auto* why = std::get_if<std::string>(&levels))
        r.message = *why;
    else
        r = law.fit({c, options, std::get<Levels>(levels), reference});
    r.model = law.name;
    r.equation = law.equation;
    r.method = law.method;
    r.units = law.units;
    r.weights = c.weights;
    r.runs = c.runs;
    r.points = static_cast<int>(c.x.size()) - r.leftOut;
    if (!c.x.empty()) {
        r.xMin = c.x.front();
        r.xMax = c.x.back();
    }
    return r;
}

}  // namespace

bool isTransientLaw(const std::string& model) {
    const Law* law = findLaw(model);
    return law && law->transient;
}

bool isRelaxationLaw(const std::string& model) {
    const Law* law = findLaw(model);
    return law && law->relaxation;
}

FitReport fitLaw(const std::string& model, const std::vector<DataPoint>& allPoints, const FitOptions& given) {
    const double cpuStart = cpuNow();
    const Law& law = lawOf(model, given);
    const FitOptions options = resolvedRange(law, allPoints, given);
    FitReport report = fitOnce(law, options, allPoints, nullptr);

    // Bootstrap over runs: draw as many runs as there are, with replacement,
    // each with all its points (its levels are measured again).
    std::map<std::string, std::vector<const DataPoint*>> byRun;
    for (const auto& p : allPoints)
        if (p.x >= options.xMin && p.x <= options.xMax) byRun[p.run];
    for (const auto& p : allPoints)
        if (const auto it = byRun.find(p.run); it != byRun.end()) it->second.push_back(&p);
    if (report.converged && byRun.size() >= 2 && options.bootstrapReplicas > 0) {
        std::vector<const std::vector<const DataPoint*>*> runs;
        for (const auto& [name, pts] : byRun) runs.push_back(&pts);
        std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
        gsl_rng_set(rng.get(), static_cast<unsigned long>(options.seed));
        std::map<std::string, std::vector<double>> samples;
        for (int b = 0; b < options.bootstrapReplicas; ++b) {
            std::vector<DataPoint> replica;
            for (std::size_t k = 0; k < runs.size(); ++k) {
                const auto& chosen = *runs[gsl_rng_uniform_int(rng.get(), runs.size())];
                for (const auto* p : chosen) {
                    DataPoint q = *p;
                    q.run = std::to_string(k);  // a run drawn twice counts twice
                    replica.push_back(q);
                }
            }
            const FitReport r = fitOnce(law, options, replica, &report);
            if (!r.converged) continue;
            ++report.bootstrapConverged;
            for (const auto& p : r.parameters)
                if (!p.fixed || p.measured) samples[p.name].push_back(p.value);
        }
        report.bootstrapReplicas = options.bootstrapReplicas;
        for (auto& p : report.parameters) {
            const auto it = samples.find(p.name);
            if ((p.fixed && !p.measured) || it == samples.end() || it->second.size() < 2) continue;
            p.bootstrapError = standardDeviation(it->second);
        }
        if (report.bootstrapConverged < report.bootstrapReplicas / 2)
            report.notes.push_back("only " + std::to_string(report.bootstrapConverged) + " of " +
                                   std::to_string(report.bootstrapReplicas) +
                                   " bootstrap replicas converged: the bootstrap errors are unreliable");
    }
    report.cpuSeconds = cpuNow() - cpuStart;
    return report;
}

FitReport fitReplica(const std::string& model, const std::vector<DataPoint>& points, const FitOptions& options,
                     const FitReport& reference) {
    const double cpuStart = cpuNow();
    const Law& law = lawOf(model, options);
    FitReport report = fitOnce(law, resolvedRange(law, points, options), points,
                               reference.converged ? &reference : nullptr);
    report.cpuSeconds = cpuNow() - cpuStart;
    return report;
}

double evaluateLaw(const FitReport& r, double x) {
    const Law* law = findLaw(r.model);
    if (!law) throw std::invalid_argument("evaluateLaw: unknown model \"" + r.model + "\"");
    return law->evaluate(r, x);
}

std::vector<std::pair<double, double>> fittedCurve(const FitReport& report, const std::vector<DataPoint>& points) {
    std::vector<std::pair<double, double>> curve;
    if (!report.converged) return curve;
    std::vector<double> xs;
    for (const auto& p : points)
        if (p.x >= report.xMin && p.x <= report.xMax) xs.push_back(p.x);
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    for (double x : xs)  // (but where the law has no value: x <= 0 of a power law, which the fit left out)
        if (const double y = evaluateLaw(report, x); std::isfinite(y)) curve.emplace_back(x, y);
    return curve;
}

}  // namespace tapsim
