// The study's claims C1-C18 (shared/spec's CLAIMS.md, restated in
// paper/claims.md), each judged on our results by a stated rule: what the
// report's claims table says, claim by claim. No number here is typed; every
// one comes from the fits and figure data the inputs hold.
//
// A rule is made of parts, each a comparison of our numbers with their errors
// ("beyond its error": by more than twice the error, the errors of two
// numbers added in quadrature). A claim holds when every part holds, holds in
// part when some do (the table names those that do not), does not hold when
// none does, and is not tested when its measurement is missing (the table
// says why). Where a part rests on the uncertainty budget's numbers (tau,
// alpha, rho_inf, K, gamma of its scenes), it is judged again under each
// choice the budget measured on them (each number plus that choice's shift,
// the others at their value), and the table names the choices that turn the
// verdict.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "Drift.h"
#include "Statistics.h"

namespace tapsim {

// A number and its error (fit/Statistics.h's Estimate: the bootstrap's error
// where there is one, else the covariance's or the standard error over runs;
// NaN where it was not measured).

// The fits and readings of one scene of Figs. 1-3.
struct SceneResult {
    std::string name;        // A-xi3
    std::string grains;      // A
    double xi = 0;           // percent
    int disks = 0, runs = 0, taps = 0;
    bool converged = false;  // the Mittag-Leffler fit (Eq. 6, rho_0 measured)
    Estimate rhoInf, rho0, tau, alpha;
    double chi2PerDof = 0;
    bool stretchedConverged = false;  // the stretched exponential, rho_0 measured
    Estimate stretchedTau, beta;
    double stretchedChi2PerDof = 0;
    Estimate lastFifth;  // mean rho over the last fifth of the taps (per-run means)
    bool hasPlateau = false;
    Plateau plateau;
};

struct PowerResult {
    bool converged = false;
    Estimate K, gamma;
    double chi2PerDof = 0;
};

// Eq. 13 and Eq. 18 of one scene (Fig. 3).
struct MobilityResult {
    std::string scene;
    bool converged = false;
    Estimate k;
    double chi2PerDof = 0;
    bool eq18Converged = false;
    Estimate m;          // the exponent of mu = c (1 - rho~)^m at high rho~
    int eq18Points = 0;
    double rhoTildeFrom = 0, rhoTildeTo = 0;  // the range of rho~ it is fitted over
};

// A block of a figure's data file (or any table with a header): its columns
// by name, as numbers (a cell that is no number is NaN) and as text (the
// states' names, a budget row's choice).
struct Block {
    std::map<std::string, std::vector<double>> columns;
    std::map<std::string, std::vector<std::string>> texts;
    // (both throw InputError naming the block when it has no such column)
    const std::vector<double>& column(const std::string& name) const;
    const std::vector<std::string>& text(const std::string& name) const;
    std::string name;
};

// One row of the budget's table (figures/budget-SCALE/budget.tsv).
struct BudgetShift {
    std::string number, choice, kind;
    double shift = 0, shiftError = 0, ownError = 0;
};

// How arches live on from tap to tap at one intensity (ArchTracking.h,
// archPersistence; `make arches`): per run the share of arches that survive
// a tap and their mean best overlap, and the means over runs.
struct ArchLives {
    double xi = 0;  // percent
    int runs = 0;
    Estimate survived, overlap;
};

struct ClaimInputs {
    std::vector<SceneResult> scenes;
    std::map<std::string, PowerResult> power;  // by grains
    std::vector<MobilityResult> mobility;
    // by the name heading it in its figure file ("fig4/1.02.tsv", ...), and
    // "A2/connectivity.tsv": the connectivity numbers at d_c = 1.02 d of the
    // constant-intensity runs of Fig. 9(b) (A-xi3), for C14
    std::map<std::string, Block> blocks;
    struct Stopping {
        std::string scene;
        double stoppedOutrightPerTap = 0;
    };
    std::vector<Stopping> stopping;
    std::vector<BudgetShift> budget;
    std::vector<ArchLives> arches;  // by increasing xi; empty: not measured
};

struct ClaimRow {
    std::string id, claim, tested, numbers, verdict, choices;
};

// The rules of C1-C18 applied to the inputs, in order.
std::vector<ClaimRow> evaluateClaims(const ClaimInputs& in);

// The steady state of each scene, both readings: the plateau that ends the
// fast rise, the mean over the last fifth and the fitted rho_inf, and the creep.
struct SteadyRow {
    std::string scene;
    std::string plateauTap, plateau, lastFifth, rhoInf, creep;
};
std::vector<SteadyRow> steadyTable(const ClaimInputs& in);

}  // namespace tapsim
