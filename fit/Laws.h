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
// Input points come as (run, x, y, sigma) rows. When there are several runs,
// the fit is made to the mean over runs at each x, weighted by the standard
// error of that mean, and the parameter errors are also estimated by a
// bootstrap over runs (runs drawn with replacement, seeded, portable).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tapsim {

struct DataPoint {
    std::string run;  // "" when the input has no run column
    double x, y;
    std::optional<double> sigma;
};

struct FitOptions {
    double xMin = -1e300, xMax = 1e300;  // fit range (x within [xMin, xMax])
    // mobility: the tau and alpha of the Mittag-Leffler fit.
    std::optional<double> tau, alpha;
    int bootstrapReplicas = 200;  // 0: no bootstrap
    std::uint64_t seed = 1;
};

struct FittedParameter {
    std::string name, unit;
    double value = 0.0;
    double error = 0.0;                    // from the covariance, scaled by chi^2/dof
    std::optional<double> bootstrapError;  // std. deviation over bootstrap replicas
    bool fixed = false;                    // held fixed (given, or at a bound)
};

struct FitReport {
    std::string model, equation, method, weights;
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
// with the report's parameter values; mobility-density gives c x^m). At
// t <= 0 the relaxation laws give rho_0 and mobility NaN, as their fits read
// such points; NaN or inf where a law has no value (a power law at x <= 0).
double evaluateLaw(const FitReport& report, double x);

}  // namespace tapsim
