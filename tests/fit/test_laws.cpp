// The fitted laws recover known parameters from synthetic data, within their
// reported errors, and refuse degenerate data with a message.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "Laws.h"
#include "MittagLeffler.h"
#include "Noise.h"

using namespace tapsim;

namespace {

// `runs` runs of rho(t) at t = 0..taps-1, each with Gaussian noise `sigma`.
std::vector<DataPoint> relaxationRuns(int runs, int taps, double sigma, unsigned long seed,
                                      double rhoInf, double rho0, double tau, double alpha) {
    Noise noise(seed);
    const MittagLeffler e(alpha);
    std::vector<DataPoint> points;
    for (int r = 0; r < runs; ++r)
        for (int t = 0; t < taps; ++t) {
            const double clean = rhoInf - (rhoInf - rho0) * e(-std::pow(t / tau, alpha));
            points.push_back({runs > 1 ? std::to_string(r) : "", double(t), clean + noise(sigma), {}});
        }
    return points;
}

FitOptions fromTap(double tMin) {
    FitOptions o;
    o.xMin = tMin;
    return o;
}

// |fitted - true| <= k * error, with the error > 0.
void checkWithin(const FitReport& r, const std::string& name, double truth, double k) {
    const auto& p = r.parameter(name);
    CAPTURE(name);
    CAPTURE(p.value);
    CAPTURE(p.error);
    CAPTURE(truth);
    CHECK(p.error > 0.0);
    CHECK(std::fabs(p.value - truth) <= k * p.error);
}

}  // namespace

TEST_CASE("Mittag-Leffler law: noiseless data give back the parameters") {
    const auto pts = relaxationRuns(1, 600, 0.0, 1, 0.84, 0.80, 40.0, 0.6);
    const FitReport r = fitLaw("mittag-leffler", pts, fromTap(5));
    REQUIRE_MESSAGE(r.converged, r.message);
    CHECK(r.parameter("rho_inf").value == doctest::Approx(0.84).epsilon(1e-7));
    CHECK(r.parameter("rho_0").value == doctest::Approx(0.80).epsilon(1e-7));
    CHECK(r.parameter("tau").value == doctest::Approx(40.0).epsilon(1e-6));
    CHECK(r.parameter("alpha").value == doctest::Approx(0.6).epsilon(1e-6));
    CHECK(r.xMin == 5.0);
    CHECK(r.points == 595);
}

TEST_CASE("Mittag-Leffler law: 8 noisy runs, parameters within 3 reported errors, bootstrap agrees") {
    const auto pts = relaxationRuns(8, 400, 2e-3, 7, 0.84, 0.80, 30.0, 0.5);
    FitOptions o = fromTap(5);
    o.bootstrapReplicas = 60;
    const FitReport r = fitLaw("mittag-leffler", pts, o);
    REQUIRE_MESSAGE(r.converged, r.message);
    CHECK(r.runs == 8);
    CHECK(r.weights == "standard error of the mean over runs");
    checkWithin(r, "rho_inf", 0.84, 3.0);
    checkWithin(r, "rho_0", 0.80, 3.0);
    checkWithin(r, "tau", 30.0, 3.0);
    checkWithin(r, "alpha", 0.5, 3.0);
    // chi^2/dof near 1 when the weights are the true scatter of the mean.
    CHECK(r.chi2PerDof == doctest::Approx(1.0).epsilon(0.25));
    // Measured: 49 of 60 replicas converge on this data set.
    CHECK(r.bootstrapConverged >= 45);
    for (const char* name : {"tau", "alpha"}) {
        const auto& p = r.parameter(name);
        REQUIRE(p.bootstrapError.has_value());
        CAPTURE(name);
        // The two error estimates agree within a factor 2 (60 replicas).
        CHECK(*p.bootstrapError > 0.5 * p.error);
        CHECK(*p.bootstrapError < 2.0 * p.error);
    }
}

TEST_CASE("Mittag-Leffler law: a replica started from the fit to all data finds the first fit's minimum") {
    // Two noisy data sets of one law: the second, fitted from the first's
    // parameters (as a bootstrap replica is), ends where its own first fit
    // from the nine starting points ends.
    const FitOptions o = fromTap(5);
    const FitReport reference = fitLaw("mittag-leffler", relaxationRuns(8, 300, 2e-3, 11, 0.84, 0.80, 25.0, 0.6), o);
    REQUIRE_MESSAGE(reference.converged, reference.message);
    const auto other = relaxationRuns(8, 300, 2e-3, 12, 0.84, 0.80, 25.0, 0.6);
    const FitReport first = fitLaw("mittag-leffler", other, o), replica = fitReplica("mittag-leffler", other, o, reference);
    REQUIRE_MESSAGE(first.converged, first.message);
    REQUIRE_MESSAGE(replica.converged, replica.message);
    CHECK(replica.model == "mittag-leffler");
    CHECK(replica.points == first.points);
    for (const char* name : {"rho_inf", "rho_0", "tau", "alpha"}) {
        CAPTURE(name);
        CHECK(replica.parameter(name).value == doctest::Approx(first.parameter(name).value).epsilon(1e-5));
    }
    CHECK(replica.chi2 == doctest::Approx(first.chi2).epsilon(1e-8));
    CHECK_FALSE(replica.parameter("alpha").bootstrapError.has_value());

    // A reference that held alpha at 1 (exponential data) holds it in the replica.
    const auto exponential = relaxationRuns(1, 400, 0.0, 1, 0.84, 0.80, 20.0, 1.0);
    const FitReport atOne = fitLaw("mittag-leffler", exponential, o);
    REQUIRE(atOne.converged);
    REQUIRE(atOne.parameter("alpha").fixed);
    const FitReport heldAtOne = fitReplica("mittag-leffler", exponential, o, atOne);
    REQUIRE(heldAtOne.converged);
    CHECK(heldAtOne.parameter("alpha").fixed);
    CHECK(heldAtOne.parameter("tau").value == doctest::Approx(20.0).epsilon(1e-6));

    // A reference that did not converge: the replica is a first fit.
    const FitReport failed = fitLaw("mittag-leffler", relaxationRuns(1, 40, 0.0, 1, 0.84, 0.84, 20.0, 0.6), o);
    REQUIRE_FALSE(failed.converged);
    const FitReport cold = fitReplica("mittag-leffler", other, o, failed);
    REQUIRE(cold.converged);
    CHECK(cold.parameter("tau").value == doctest::Approx(first.parameter("tau").value).epsilon(1e-5));
}

TEST_CASE("Mittag-Leffler law: the reported errors have the right size (pull distribution)") {
    // 30 independent noisy curves: the pulls (fit - truth)/error of alpha
    // have mean ~0 and standard deviation ~1.
    double sum = 0.0, sum2 = 0.0;
    const int n = 30;
    for (int k = 0; k < n; ++k) {
        const auto pts = relaxationRuns(1, 300, 1e-3, 100 + k, 0.85, 0.80, 20.0, 0.7);
        FitOptions o = fromTap(5);
        const FitReport r = fitLaw("mittag-leffler", pts, o);
        REQUIRE_MESSAGE(r.converged, r.message);
        const double pull = (r.parameter("alpha").value - 0.7) / r.parameter("alpha").error;
        sum += pull;
        sum2 += pull * pull;
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    CHECK(std::fabs(mean) < 0.6);
    CHECK(sd > 0.6);
    CHECK(sd < 1.5);
}

TEST_CASE("Mittag-Leffler law: small alpha is recovered") {
    const auto pts = relaxationRuns(1, 2000, 0.0, 1, 0.84, 0.78, 5.0, 0.1);
    const FitReport r = fitLaw("mittag-leffler", pts, fromTap(5));
    REQUIRE_MESSAGE(r.converged, r.message);
    CHECK(r.parameter("alpha").value == doctest::Approx(0.1).epsilon(1e-5));
    CHECK(r.parameter("tau").value == doctest::Approx(5.0).epsilon(1e-4));
}

TEST_CASE("Mittag-Leffler law: noiseless exponential data end at alpha = 1, said so") {
    std::vector<DataPoint> pts;
    for (int t = 0; t < 300; ++t) pts.push_back({"", double(t), 0.84 - 0.04 * std::exp(-t / 25.0), {}});
    const FitReport r = fitLaw("mittag-leffler", pts, fromTap(5));
    REQUIRE_MESSAGE(r.converged, r.message);
    CHECK(r.parameter("alpha").fixed);
    CHECK(r.parameter("alpha").value == 1.0);
    REQUIRE(!r.notes.empty());
    CHECK(r.notes.front().find("upper bound 1") != std::string::npos);
    CHECK(r.parameter("tau").value == doctest::Approx(25.0).epsilon(1e-6));
}

TEST_CASE("Mittag-Leffler law: noisy exponential data give alpha consistent with 1") {
    Noise noise(3);
    std::vector<DataPoint> pts;
    for (int t = 0; t < 300; ++t)
        pts.push_back({"", double(t), 0.84 - 0.04 * std::exp(-t / 25.0) + noise(1e-4), {}});
    const FitReport r = fitLaw("mittag-leffler", pts, fromTap(5));
    REQUIRE_MESSAGE(r.converged, r.message);
    // Either alpha ran to its bound and was fixed at 1 (with a note), or it
    // is consistent with 1 within three errors.
    const auto& alpha = r.parameter("alpha");
    if (alpha.fixed) {
        CHECK(alpha.value == 1.0);
        REQUIRE(!r.notes.empty());
        CHECK(r.notes.front().find("upper bound 1") != std::string::npos);
    } else {
        CHECK(std::fabs(alpha.value - 1.0) <= 3.0 * alpha.error);
    }
    checkWithin(r, "tau", 25.0, 3.0);
}

TEST_CASE("degenerate data fail with a message, never with NaN") {
    SUBCASE("already at steady state") {
        Noise noise(5);
        std::vector<DataPoint> pts;
        for (int t = 0; t < 200; ++t) pts.push_back({"", double(t), 0.84 + noise(1e-4), {}});
        const FitReport r = fitLaw("mittag-leffler", pts, fromTap(5));
        CHECK_FALSE(r.converged);
        CHECK(!r.message.empty());
        // (the measured rho_0 of one run has no standard error: NaN, by definition)
        for (const auto& p : r.parameters) CHECK(std::isfinite(p.error) != (p.measured && r.runs == 1));
    }
    SUBCASE("too few points") {
        // 3 points (t = 5, 6, 7) for rho_inf, tau, alpha (rho_0 measured), or 4 parameters with rho_0 fitted
        const auto pts = relaxationRuns(1, 8, 0.0, 1, 0.84, 0.80, 4.0, 0.6);
        FitOptions o = fromTap(5);
        const FitReport r = fitLaw("mittag-leffler", pts, o);
        CHECK_FALSE(r.converged);
        CHECK(r.message.find("3 parameters need at least 4 points") != std::string::npos);
        o.rho0 = Level::fitted;
        CHECK(fitLaw("mittag-leffler", pts, o).message.find("4 parameters need at least 5 points") != std::string::npos);
    }
    SUBCASE("rho_0 measured, but no point at t = 0") {
        auto pts = relaxationRuns(1, 100, 0.0, 1, 0.84, 0.80, 10.0, 0.6);
        pts.erase(pts.begin());
        const FitReport r = fitLaw("mittag-leffler", pts, fromTap(5));
        CHECK_FALSE(r.converged);
        CHECK(r.message.find("no point at t = 0") != std::string::npos);
    }
    SUBCASE("no point in the range") {
        const auto pts = relaxationRuns(1, 4, 0.0, 1, 0.84, 0.80, 4.0, 0.6);
        const FitReport r = fitLaw("stretched", pts, fromTap(5));
        CHECK_FALSE(r.converged);
        CHECK(r.message == "no points in the fit range");
    }
}

TEST_CASE("Eq. 6 as the study defines it: rho_0 is the mean over runs at t = 0, held fixed") {
    const auto pts = relaxationRuns(8, 300, 2e-3, 29, 0.85, 0.79, 20.0, 0.7);
    double sum = 0.0, ss = 0.0;
    std::vector<double> atZero;
    for (const auto& p : pts)
        if (p.x == 0.0) atZero.push_back(p.y);
    REQUIRE(atZero.size() == 8);
    for (double y : atZero) sum += y;
    const double mean = sum / 8.0;
    for (double y : atZero) ss += (y - mean) * (y - mean);
    FitOptions o = fromTap(5);
    o.bootstrapReplicas = 60;
    const FitReport r = fitLaw("mittag-leffler", pts, o);
    REQUIRE_MESSAGE(r.converged, r.message);
    const auto& rho0 = r.parameter("rho_0");
    CHECK(rho0.fixed);
    CHECK(rho0.measured);
    CHECK(rho0.value == doctest::Approx(mean).epsilon(1e-15));
    CHECK(rho0.error == doctest::Approx(std::sqrt(ss / 7.0 / 8.0)).epsilon(1e-12));
    // rho_0 is no parameter of the least squares ...
    CHECK(r.covarianceOrder == std::vector<std::string>{"rho_inf", "tau", "alpha"});
    // ... but measured again in each replica: its bootstrap error is its standard error, within the bootstrap's noise
    REQUIRE(rho0.bootstrapError.has_value());
    CHECK(*rho0.bootstrapError == doctest::Approx(rho0.error).epsilon(0.35));
    checkWithin(r, "rho_inf", 0.85, 3.0);
    checkWithin(r, "rho_0", 0.79, 3.0);
    // The covariance errors of tau and alpha hold rho_0 fixed, so they leave
    // its error out; the bootstrap's carry it (here tau is 3.5 covariance
    // errors off, 0.8 bootstrap errors).
    for (const auto& [name, truth] : {std::pair{"tau", 20.0}, std::pair{"alpha", 0.7}}) {
        const auto& p = r.parameter(name);
        CAPTURE(name);
        REQUIRE(p.bootstrapError.has_value());
        CHECK(*p.bootstrapError > p.error);
        CHECK(std::fabs(p.value - truth) <= 3.0 * *p.bootstrapError);
    }
}

TEST_CASE("rho_inf held at the mean over the steady state (the last fifth of the taps), rho_0 fitted") {
    // A stretched exponential (beta 0.8, tau 10) that is at its plateau over the last fifth
    Noise noise(31);
    std::vector<DataPoint> pts;
    for (int run = 0; run < 4; ++run)
        for (int t = 0; t <= 200; ++t)
            pts.push_back({std::to_string(run), double(t), 0.85 - 0.06 * std::exp(-std::pow(t / 10.0, 0.8)) + noise(1e-3), {}});
    // taps 160..200 (fit/Drift.h, steadyState(200)): each run's mean, then their mean
    double sum = 0.0;
    int n = 0;
    for (const auto& p : pts)
        if (p.x >= 160.0) {
            sum += p.y;
            ++n;
        }
    REQUIRE(n == 4 * 41);
    FitOptions o = fromTap(5);
    o.rho0 = Level::fitted;
    o.rhoInf = Level::measured;
    const FitReport r = fitLaw("stretched", pts, o);
    REQUIRE_MESSAGE(r.converged, r.message);
    CHECK(r.parameter("rho_inf").measured);
    CHECK_FALSE(r.parameter("rho_0").fixed);
    CHECK(r.parameter("rho_inf").value == doctest::Approx(sum / n).epsilon(1e-14));
    CHECK(r.covarianceOrder == std::vector<std::string>{"rho_0", "tau", "beta"});
    checkWithin(r, "tau", 10.0, 3.0);
    checkWithin(r, "beta", 0.8, 3.0);

    // The Mittag-Leffler law's algebraic tail is not at its plateau over the
    // last fifth: held there, rho_inf sits below the law's and tau grows.
    const auto slow = relaxationRuns(1, 201, 0.0, 1, 0.85, 0.79, 15.0, 0.8);
    const FitReport held = fitLaw("mittag-leffler", slow, o);
    REQUIRE_MESSAGE(held.converged, held.message);
    CHECK(held.parameter("rho_inf").value < 0.85 - 1e-3);
    CHECK(held.parameter("tau").value > 1.2 * 15.0);  // (measured: 19.6)
}

TEST_CASE("stretched exponential: noisy data, parameters within 3 errors") {
    Noise noise(11);
    std::vector<DataPoint> pts;
    for (int t = 0; t < 500; ++t)
        pts.push_back({"", double(t), 0.84 - 0.05 * std::exp(-std::pow(t / 50.0, 0.45)) + noise(5e-4), {}});
    const FitReport r = fitLaw("stretched", pts, fromTap(5));
    REQUIRE_MESSAGE(r.converged, r.message);
    checkWithin(r, "tau", 50.0, 3.0);
    checkWithin(r, "beta", 0.45, 3.0);
    checkWithin(r, "rho_inf", 0.84, 3.0);
}

TEST_CASE("power law tau = K xi^(-gamma/2) with 5% errors") {
    Noise noise(13);
    std::vector<DataPoint> pts;
    for (double xi : {0.001, 0.005, 0.01, 0.02, 0.03, 0.05, 0.07}) {
        const double tau = 2.0 * std::pow(xi, -1.3 / 2.0);
        pts.push_back({"", xi, tau * (1.0 + noise(0.05)), 0.05 * tau});
    }
    const FitReport r = fitLaw("power", pts, FitOptions{});
    REQUIRE_MESSAGE(r.converged, r.message);
    CHECK(r.weights == "sigma column");
    checkWithin(r, "K", 2.0, 3.0);
    checkWithin(r, "gamma", 1.3, 3.0);
}

TEST_CASE("mobility Eq. 13: k recovered with tau and alpha given") {
    const double tau = 12.0, alpha = 0.55, k = 3.0;
    const MittagLeffler e0(alpha, 0.0);
    Noise noise(17);
    std::vector<DataPoint> pts;
    for (int t = 1; t < 300; ++t) {
        const double mu = -(1.0 / k) / t * e0(-std::pow(t / tau, alpha));
        pts.push_back({"", double(t), mu * (1.0 + noise(0.02)), 0.02 * std::fabs(mu)});
    }
    FitOptions o = fromTap(5);
    o.tau = tau;
    o.alpha = alpha;
    const FitReport r = fitLaw("mobility", pts, o);
    REQUIRE_MESSAGE(r.converged, r.message);
    checkWithin(r, "k", k, 3.0);
    CHECK(r.parameter("tau").fixed);
}

TEST_CASE("mobility-density Eq. 18: exponent 1 + 1/alpha recovered") {
    Noise noise(19);
    std::vector<DataPoint> pts;
    const double alpha = 0.6, m = 1.0 + 1.0 / alpha;
    for (double rt = 0.5; rt < 0.99; rt += 0.01)
        pts.push_back({"", rt, 0.02 * std::pow(1.0 - rt, m) * std::exp(noise(0.03)), {}});
    const FitReport r = fitLaw("mobility-density", pts, FitOptions{});
    REQUIRE_MESSAGE(r.converged, r.message);
    checkWithin(r, "m", m, 3.0);
    checkWithin(r, "alpha_eff", alpha, 3.0);
}

// Noiseless data of every law at known parameters (x, y, and what the fit needs).
struct Synthetic {
    std::vector<DataPoint> points;
    FitOptions options;
    std::vector<std::pair<std::string, double>> truth;
};
Synthetic syntheticData(const std::string& law) {
    Synthetic s;
    auto add = [&](double x, double y) { s.points.push_back({"", x, y, {}}); };
    if (law == "mittag-leffler" || law == "stretched") {
        const MittagLeffler e(0.7);
        for (int t = 0; t <= 200; ++t)
            add(t, 0.85 - 0.06 * (law == "stretched" ? std::exp(-std::pow(t / 20.0, 0.7)) : e(-std::pow(t / 20.0, 0.7))));
        s.truth = {{"rho_inf", 0.85}, {"rho_0", 0.79}, {"tau", 20.0}, {law == "stretched" ? "beta" : "alpha", 0.7}};
    } else if (law == "power") {
        for (double xi : {0.1, 0.5, 1.0, 2.0, 3.0, 5.0}) add(xi, 40.0 * std::pow(xi, -1.7 / 2.0));
        s.truth = {{"K", 40.0}, {"gamma", 1.7}};
    } else if (law == "mobility") {
        const MittagLeffler e0(0.8, 0.0);
        for (int t = 0; t <= 200; ++t) add(t, -(1.0 / 1.5) / t * e0(-std::pow(t / 15.0, 0.8)));
        s.points.erase(s.points.begin());  // (t = 0: no value)
        s.options.tau = 15.0;
        s.options.alpha = 0.8;
        s.truth = {{"k", 1.5}};
    } else if (law == "mobility-density") {
        for (double rt = 0.3; rt < 0.99; rt += 0.01) add(rt, 0.02 * std::pow(1.0 - rt, 2.5));
        s.truth = {{"c", 0.02}, {"m", 2.5}};
    } else if (law == "tail") {
        for (double v = 0.0; v < 2.0; v += 0.02) add(v, v < 0.1 ? v / 0.1 : 3.0 * std::exp(-v / 0.15));
        s.truth = {{"v0", 0.15}, {"A", 3.0}};
    }
    if (isTransientLaw(law)) s.options.xMin = kTransientFrom;
    return s;
}

TEST_CASE("every law: noiseless data come back, and the curve fit --curve writes is the law at the fitted points") {
    for (const auto& law : lawNames()) {
        CAPTURE(law);
        const Synthetic s = syntheticData(law);
        REQUIRE_MESSAGE(!s.truth.empty(), "no synthetic data for law " << law << ": add it here");
        const FitReport r = fitLaw(law, s.points, s.options);
        REQUIRE_MESSAGE(r.converged, r.message);
        CHECK(r.model == law);
        CHECK(!r.units.empty());
        for (const auto& [name, value] : s.truth) {
            CAPTURE(name);
            CHECK(r.parameter(name).value == doctest::Approx(value).epsilon(1e-6));
        }
        const auto curve = fittedCurve(r, s.points);
        CHECK(curve.size() == static_cast<std::size_t>(r.points));
        for (const auto& [x, y] : curve) {
            CAPTURE(x);
            CHECK(y == evaluateLaw(r, x));
            // the input, where the law has fitted it exactly
            for (const auto& p : s.points)
                if (p.x == x) CHECK(y == doctest::Approx(p.y).epsilon(1e-6));
        }
    }
}

TEST_CASE("tail of P(v): v0 recovered; the default range starts right of the peak") {
    Noise noise(23);
    std::vector<DataPoint> pts;
    for (double v = 0.0; v < 2.0; v += 0.02) {
        // A peak at 0.1, then an exponential tail with v0 = 0.15.
        const double p = v < 0.1 ? v / 0.1 : std::exp(-(v - 0.1) / 0.15);
        pts.push_back({"", v, p * std::exp(noise(0.02)), {}});
    }
    const FitReport r = fitLaw("tail", pts, FitOptions{});
    REQUIRE_MESSAGE(r.converged, r.message);
    CHECK(r.xMin > 0.1);
    checkWithin(r, "v0", 0.15, 3.0);
}
