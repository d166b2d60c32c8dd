// The laws fitted to the simulation results (paper/model.md, "Laws fitted";
// equation numbers are the study's):
//
//   mittag-leffler   rho(t) = rho_inf - (rho_inf - rho_0) E_alpha[-(t/tau)^alpha]   (Eq. 6)
//   stretched        rho(t) = rho_inf - (rho_inf - rho_0) exp[-(t/tau)^beta]
//   power            tau(xi) = K xi^(-gamma/2), fitted as a line in log-log space   (Eq. 9;
//                    the figures give xi in percent, as the study writes it)
//   mobility         mu(t) = -(1/k) (1/t) E_{alpha,0}[-(t/tau)^alpha], k fitted,
//                    tau and alpha given (from the Mittag-Leffler fit)            (Eq. 13)
//   mobility-density mu = c (1 - rho~)^m, fitted as a line in log-log space; Eq. 18
//                    predicts m = 1 + 1/alpha, so alpha_eff = 1/(m - 1) is reported (Eq. 18)
//   tail             P(v) = A exp(-v / v0), a line in (v, log P) over the tail    (Fig. 7)
//
// Units: t in taps, rho dimensionless, tau in taps, xi in the unit the data
// give it (the figures: percent, so K is in taps for xi in %), mu in disk
// diameters per tap, v dimensionless (pore area / disk area).
//
// The levels of the relaxation laws (mittag-leffler, stretched) are, by
// default, those the study defines: rho_0 "the initial packing fraction", the
// mean over runs of rho at t = 0, read off the data and held fixed (Level::
// measured); rho_inf fitted. The other readings (rho_0 fitted, rho_inf the
// mean over the steady state, fit/Drift.h's last fifth of taps) are choices of
// the uncertainty budget. A measured level is recomputed in every bootstrap
// replica from the runs it draws, so its spread over runs enters the
// bootstrap errors of tau and alpha.
//
// Input points come as (run, x, y, sigma) rows. When there are several runs,
// the fit is made to the mean over runs at each x, weighted by the standard
// error of that mean, and the parameter errors are also estimated by a
// bootstrap over runs (runs drawn with replacement, seeded, portable).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "Statistics.h"

namespace tapsim {

// The version of the fits' numbers (fit/VERSION): it names cached fits and
// stored budget results, and is bumped whenever a fit's numbers can change.
inline constexpr const char* kFitVersion = TAPSIM_FIT_VERSION;

struct DataPoint {
    std::string run;  // "" when the input has no run column
    double x, y;
    std::optional<double> sigma;
};

// How a level of a relaxation law enters its fit.
enum class Level {
    fitted,    // a free parameter of the least squares
    measured,  // read off the data (above) and held fixed
};

struct FitOptions {
    double xMin = -1e300, xMax = 1e300;  // fit range (x within [xMin, xMax])
    // mobility: the tau and alpha of the Mittag-Leffler fit.
    std::optional<double> tau, alpha;
    // mittag-leffler and stretched: rho_0 and rho_inf (above).
    Level rho0 = Level::measured, rhoInf = Level::fitted;
    int bootstrapReplicas = 200;  // 0: no bootstrap
    std::uint64_t seed = 1;
};

struct FittedParameter {
    std::string name, unit;
    double value = 0.0;
    double error = 0.0;                    // from the covariance, scaled by chi^2/dof
    std::optional<double> bootstrapError;  // std. deviation over bootstrap replicas
    bool fixed = false;                    // held fixed (given, measured, or at a bound)
    // Read off the data (Level::measured), not fitted: its error is the
    // standard error of that mean over runs (NaN for one run), its bootstrap
    // error the spread over the replicas.
    bool measured = false;
};

struct FitReport {
    std::string model, equation, method, weights;
    std::string units;  // of x, y and the parameters (the law's)
    std::vector<FittedParameter> parameters;
    std::vector<std::string> covarianceOrder;     // names of the free parameters
    std::vector<std::vector<double>> covariance;  // of those, in that order
    double chi2 = 0.0, chi2PerDof = 0.0;
    int dof = 0, points = 0, runs = 0, iterations = 0;  // points: those fitted (of the mean curve)
    int leftOut = 0;  // points of the fit range the law cannot take (y <= 0 of a log, ...): notes.front() says why
    double xMin = 0.0, xMax = 0.0;  // the x range actually used
    bool converged = false;
    std::string message;  // why the fit failed, "" when it converged
    std::vector<std::string> notes;
    int bootstrapReplicas = 0, bootstrapConverged = 0;
    double cpuSeconds = 0.0;

    const FittedParameter& parameter(const std::string& name) const;
};

// The model names accepted by fitLaw, in the order of the table above.
const std::vector<std::string>& lawNames();

// The laws of the compaction transient (mittag-leffler, stretched, mobility):
// fitted from x = kTransientFrom unless a first x is given, since the fits of
// Eq. 6 skip the first 5..10 taps (paper/choices.md, "Fits").
bool isTransientLaw(const std::string& model);
inline constexpr double kTransientFrom = 5.0;

// The relaxation laws, whose levels rho_0 and rho_inf FitOptions sets.
bool isRelaxationLaw(const std::string& model);

// The steady-state level of runs of rho(t) (x in taps): the mean over runs of
// each run's mean over the last fifth of the taps (fit/Drift.h, steadyState
// of the last tap), with its standard error over runs (fit/Statistics.h);
// rho_inf where it is measured. NaN for no points.
Estimate steadyLevel(const std::vector<DataPoint>& points);

// Fits `model` (one of lawNames()) to the points. Never throws on bad data:
// a failed fit has converged = false and a message naming the cause. Throws
// std::invalid_argument for an unknown model or missing mobility options.
FitReport fitLaw(const std::string& model, const std::vector<DataPoint>& points,
                 const FitOptions& options);

// The fit of a replica of the data `reference` is the fit to (runs drawn
// again, another fit range or weights), started from reference's parameters
// alone, as fitLaw's own bootstrap replicas are: the relaxation laws then
// make one start near the minimum instead of a first fit's nine (the other
// laws have a closed form or one start and fit as fitLaw does). No bootstrap
// (options.bootstrapReplicas is not read); a reference that did not converge
// gives a first fit.
FitReport fitReplica(const std::string& model, const std::vector<DataPoint>& points, const FitOptions& options,
                     const FitReport& reference);

// The fitted law of a converged report at x (the formulas of the table above,
// with the report's parameter values). At t <= 0 the relaxation laws give
// rho_0 and mobility NaN, as their fits read such points; NaN or inf where a
// law has no value (a power law at x <= 0, mobility-density at rho~ > 1).
double evaluateLaw(const FitReport& report, double x);

// The fitted law at every distinct x of `points` in the report's range, in
// increasing x, where it has a finite value (fit --curve); none for a report
// that did not converge.
std::vector<std::pair<double, double>> fittedCurve(const FitReport& report, const std::vector<DataPoint>& points);

}  // namespace tapsim
