// E_{alpha,beta}(z): against the MPFR reference table, against identities
// computed independently in double precision, and its derivatives against
// finite differences of the (verified) values.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gsl/gsl_sf_erf.h>
#include <gsl/gsl_sf_gamma.h>

#include "MittagLeffler.h"

using tapsim::MittagLeffler;

namespace {

struct ReferenceRow {
    double alpha, beta, x;
    long double value;
};

std::vector<ReferenceRow> readReference() {
    std::ifstream in(TAPSIM_MLF_REFERENCE);
    REQUIRE_MESSAGE(in.good(), "cannot open " TAPSIM_MLF_REFERENCE);
    std::vector<ReferenceRow> rows;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line.rfind("alpha", 0) == 0) continue;
        std::istringstream s(line);
        ReferenceRow r{};
        std::string value;
        s >> r.alpha >> r.beta >> r.x >> value;
        r.value = std::stold(value);
        rows.push_back(r);
    }
    return rows;
}

double relativeError(double computed, long double reference) {
    return static_cast<double>(std::fabs((computed - reference) / reference));
}

// exp(x^2) erfc(x) without overflow: x^2 split exactly into hi + lo (Dekker)
// for x < 10, the asymptotic series (error below e^-100) beyond.
double scaledErfc(double x) {
    if (x < 10.0) {
        const double c = 134217729.0 * x;
        const double xh = c - (c - x), xl = x - xh;
        const double hi = x * x;
        const double lo = ((xh * xh - hi) + 2.0 * xh * xl) + xl * xl;
        return std::exp(hi) * (1.0 + lo) * gsl_sf_erfc(x);
    }
    const double r = 1.0 / (2.0 * x * x);
    double term = 1.0, sum = 1.0;
    for (int k = 1; k < 60 && std::fabs(term) > 1e-18; ++k) {
        term *= -(2.0 * k - 1.0) * r;
        sum += term;
    }
    return sum / (x * std::sqrt(M_PI));
}

const std::vector<double> wideX = {0,   1e-9, 1e-4, 0.03, 0.1, 0.2, 0.49, 0.5, 0.51, 0.8, 1,
                                   1.7, 2.5,  3.9,  6.5,  9.9, 14,  33,   77,  190,  420, 1e3,
                                   5e3, 2e4,  1e5,  1e6,  1e7, 1e8};

}  // namespace

TEST_CASE("E_{alpha,beta}(-x) agrees with the MPFR table to 1e-13 relative") {
    const auto rows = readReference();
    REQUIRE(rows.size() > 3000);
    // Worst relative error per (alpha, beta kind), printed for the record.
    std::map<std::string, double> worst;
    std::map<std::pair<double, double>, MittagLeffler> functions;
    for (const auto& r : rows) {
        auto it = functions.find({r.alpha, r.beta});
        if (it == functions.end())
            it = functions.emplace(std::make_pair(r.alpha, r.beta), MittagLeffler(r.alpha, r.beta)).first;
        const double computed = it->second(-r.x);
        const double err = relativeError(computed, r.value);
        CAPTURE(r.alpha);
        CAPTURE(r.beta);
        CAPTURE(r.x);
        // At alpha = 1, beta outside {0, 1, 2} has only the contour (header).
        const bool contourOnly = r.alpha == 1.0 && r.beta != 0.0 && r.beta != 1.0 && r.beta != 2.0;
        CHECK(err <= (contourOnly ? 1e-12 : 1e-13));
        const std::string kind = r.beta == 1.0     ? "beta=1"
                                 : r.beta == 0.0   ? "beta=0"
                                 : r.beta == r.alpha ? "beta=alpha"
                                                     : "beta=" + std::to_string(r.beta).substr(0, 3);
        const std::string region = r.alpha > 0.9 ? " alpha>0.9" : " alpha<=0.9";
        double& w = worst[kind + region];
        w = std::max(w, err);
    }
    for (const auto& [kind, err] : worst) MESSAGE(kind << ": max relative error " << err);
}

TEST_CASE("E_{1/2}(-x) = exp(x^2) erfc(x) from 0 to 1e8") {
    const MittagLeffler e(0.5);
    for (double x = 0.0; x < 1e8; x = x < 1 ? x + 0.0625 : x * 1.37) {
        CAPTURE(x);
        CHECK(std::fabs(e(-x) / scaledErfc(x) - 1.0) <= 1e-13);
    }
}

TEST_CASE("E_1(z) = exp(z) is approached continuously as alpha -> 1") {
    // For alpha = 1 - d the difference from exp(z) is O(d) (the algebraic tail
    // ~ d / x at large x); alpha = 1 itself is exact.
    for (double d : {1e-6, 1e-9, 1e-12}) {
        const MittagLeffler e(1.0 - d);
        for (double x : {0.05, 0.3, 0.7, 1.5, 4.0, 9.0, 20.0}) {
            CAPTURE(d);
            CAPTURE(x);
            CHECK(std::fabs(e(-x) - std::exp(-x)) <= 10.0 * d);
        }
    }
    const MittagLeffler one(1.0);
    for (double x : wideX)
        if (x < 700) CHECK(one(-x) == std::exp(-x));
}

TEST_CASE("E_{1,2}(z) = (exp(z) - 1)/z and E_{1,0}(z) = z exp(z)") {
    const MittagLeffler e12(1.0, 2.0), e10(1.0, 0.0);
    for (double x : wideX) {
        if (x == 0) continue;
        CHECK(std::fabs(e12(-x) / (-std::expm1(-x) / x) - 1.0) <= 1e-15);
        if (x < 700) CHECK(std::fabs(e10(-x) / (-x * std::exp(-x)) - 1.0) <= 1e-15);
    }
}

TEST_CASE("recurrence E_{a,b}(z) = 1/Gamma(b) + z E_{a,a+b}(z)") {
    for (double a : {0.02, 0.13, 0.5, 0.77, 0.9, 0.93, 0.999}) {
        for (double b : {0.0, 0.5, 1.0}) {
            const MittagLeffler lhs(a, b), rhs(a, a + b);
            for (double x : wideX) {
                const double right = tapsim::reciprocalGamma(b) - x * rhs(-x);
                // The recurrence itself cancels: compare on the scale of its terms.
                const double scale = std::fabs(tapsim::reciprocalGamma(b)) + x * std::fabs(rhs(-x));
                CAPTURE(a);
                CAPTURE(b);
                CAPTURE(x);
                CHECK(std::fabs(lhs(-x) - right) <= 1e-13 * scale);
            }
        }
    }
}

TEST_CASE("large-x asymptotic series E_{a,b}(-x) ~ sum_k (-1)^(k+1) x^-k / Gamma(b - a k)") {
    for (double a : {0.02, 0.3, 0.5, 0.8, 0.95}) {
        for (double b : {0.0, 1.0, a}) {
            const MittagLeffler e(a, b);
            for (double x : {1e5, 1e6, 1e7, 1e8}) {
                double sum = 0.0, sign = 1.0;
                for (int k = 1; k <= 4; ++k, sign = -sign)
                    sum += sign * std::pow(x, -k) * tapsim::reciprocalGamma(b - a * k);
                CAPTURE(a);
                CAPTURE(b);
                CAPTURE(x);
                CHECK(std::fabs(e(-x) / sum - 1.0) <= 1e-13);
            }
        }
    }
}

TEST_CASE("derivatives agree with central differences of the values") {
    for (double a : {0.05, 0.35, 0.6, 0.85, 0.95, 0.995}) {
        for (double b : {0.0, 1.0, a}) {
            const MittagLeffler e(a, b);
            for (double x : {0.05, 0.4, 0.8, 2.0, 7.0, 40.0, 1e3, 1e6}) {
                const auto d = e.withDerivatives(-x);
                CHECK(d.value == e(-x));
                const double hz = 1e-5 * std::max(x, 1e-2);
                const double dz = (e(-x + hz) - e(-x - hz)) / (2 * hz);
                const double ha = 1e-6;
                const double da = (MittagLeffler(a + ha, b)(-x) - MittagLeffler(a - ha, b)(-x)) / (2 * ha);
                // beta = 0 is the end of the domain: a one-sided second-order difference there.
                const double hb = 1e-6;
                const double db =
                    b == 0.0 ? (-3 * e(-x) + 4 * MittagLeffler(a, hb)(-x) - MittagLeffler(a, 2 * hb)(-x)) / (2 * hb)
                             : (MittagLeffler(a, b + hb)(-x) - MittagLeffler(a, b - hb)(-x)) / (2 * hb);
                CAPTURE(a);
                CAPTURE(b);
                CAPTURE(x);
                CHECK(std::fabs(d.dz - dz) <= 3e-7 * (std::fabs(dz) + std::fabs(d.value) / std::max(x, 1.0)));
                CHECK(std::fabs(d.dalpha - da) <= 3e-7 * (std::fabs(da) + std::fabs(d.value)));
                // dbeta is the weak one (header): measured up to ~7e-5 at alpha = 0.05.
                CHECK(std::fabs(d.dbeta - db) <= 1e-4 * (std::fabs(db) + std::fabs(d.value)));
            }
        }
    }
}

TEST_CASE("a coarser tolerance uses fewer nodes and still meets it") {
    const auto rows = readReference();
    for (double tol : {1e-4, 1e-8, 1e-12}) {
        double worst = 0.0;
        for (const auto& r : rows) {
            if (r.beta != 1.0 || r.alpha > 0.9) continue;
            worst = std::max(worst, relativeError(MittagLeffler(r.alpha, 1.0, tol)(-r.x), r.value));
        }
        CAPTURE(tol);
        CHECK(worst <= tol);
        CHECK(MittagLeffler(0.5, 1.0, tol).contourNodes() < MittagLeffler(0.5, 1.0).contourNodes());
    }
}

TEST_CASE("arguments outside the domain are refused, not turned into NaN") {
    CHECK_THROWS_AS(MittagLeffler(0.0), std::domain_error);
    CHECK_THROWS_AS(MittagLeffler(1.5), std::domain_error);
    CHECK_THROWS_AS(MittagLeffler(std::nan("")), std::domain_error);
    CHECK_THROWS_AS(MittagLeffler(0.5, -0.1), std::domain_error);
    CHECK_THROWS_AS(MittagLeffler(0.5, 2.5), std::domain_error);
    const MittagLeffler e(0.5);
    CHECK_THROWS_AS(e(0.1), std::domain_error);
    CHECK_THROWS_AS(e(std::nan("")), std::domain_error);
    CHECK(e(-1e300) > 0.0);
    CHECK(std::isfinite(e(-1e300)));
}

TEST_CASE("1/Gamma and its derivative, including the poles") {
    CHECK(tapsim::reciprocalGamma(0.0) == 0.0);
    CHECK(tapsim::reciprocalGamma(-3.0) == 0.0);
    CHECK(tapsim::reciprocalGammaDerivative(0.0) == doctest::Approx(1.0).epsilon(1e-15));
    CHECK(tapsim::reciprocalGammaDerivative(-1.0) == doctest::Approx(-1.0).epsilon(1e-15));
    CHECK(tapsim::reciprocalGammaDerivative(-2.0) == doctest::Approx(2.0).epsilon(1e-15));
    const double y = -1.3, h = 1e-6;
    CHECK(tapsim::reciprocalGammaDerivative(y) ==
          doctest::Approx((tapsim::reciprocalGamma(y + h) - tapsim::reciprocalGamma(y - h)) / (2 * h))
              .epsilon(1e-8));
}
