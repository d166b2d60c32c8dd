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
        for (const auto& p : r.parameters) CHECK(std::isfinite(p.error));
    }
    SUBCASE("too few points") {
        const auto pts = relaxationRuns(1, 8, 0.0, 1, 0.84, 0.80, 4.0, 0.6);
        const FitReport r = fitLaw("mittag-leffler", pts, fromTap(5));
        CHECK_FALSE(r.converged);
        CHECK(r.message.find("at least 5 points") != std::string::npos);
    }
    SUBCASE("no point in the range") {
        const auto pts = relaxationRuns(1, 4, 0.0, 1, 0.84, 0.80, 4.0, 0.6);
        const FitReport r = fitLaw("stretched", pts, fromTap(5));
        CHECK_FALSE(r.converged);
        CHECK(r.message == "no points in the fit range");
    }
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
