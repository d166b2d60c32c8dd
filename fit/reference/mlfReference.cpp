// Reference values of the Mittag-Leffler function E_{alpha,beta}(-x) in
// high-precision arithmetic (GNU MPFR), independent of fit/MittagLeffler.cpp.
//
//   E_{a,b}(-x) = sum_{n>=0} (-x)^n / Gamma(a n + b)                    (series)
//   E_{a,b}(-x) = sum_{k=1}^{K} (-1)^{k+1} x^{-k} / Gamma(b - a k) + R_K (asymptotic)
//
// The remainder R_K of the asymptotic expansion follows from the real-line
// (collapsed Hankel) representation, valid for 0 < a < 1:
//   |R_K| <= Gamma(a (K + 1) - b + 1) / (pi m(a) x^(K+1)),
//   m(a) = 1 for a <= 1/2, m(a) = sin(pi a) for a > 1/2,
// so the asymptotic sum is used only where this bound is below 2^-90 |E|.
// Otherwise the alternating series is summed in a working precision chosen
// from the size of the largest term, and the sum is accepted only when a
// second summation with 128 more bits agrees with it to 2^-90 relative.
// Every value printed thus carries at least 25 correct significant digits.
//
// Alpha, beta and x are the exact binary values of the doubles listed below,
// so the table can be compared with a double-precision implementation without
// any decimal rounding of the arguments.
//
// Build and run (writes the committed table):
//   cmake --build build --target mlf_reference_table
// which runs build/fit/mlf_reference > fit/reference/mlf_reference.tsv.
#include <mpfr.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

struct Big {
    mpfr_t v;
    explicit Big(mpfr_prec_t p) { mpfr_init2(v, p); }
    ~Big() { mpfr_clear(v); }
    Big(const Big&) = delete;
    Big& operator=(const Big&) = delete;
};

// 1/Gamma(y) at the current precision of `out` (0 at y = 0, -1, -2, ...).
void reciprocalGamma(mpfr_t out, const mpfr_t y) {
    if (mpfr_integer_p(y) && mpfr_sgn(y) <= 0) {
        mpfr_set_zero(out, 1);
        return;
    }
    mpfr_gamma(out, y, MPFR_RNDN);
    mpfr_ui_div(out, 1, out, MPFR_RNDN);
}

// The series at precision `prec`, into `out` (precision of `out` is kept).
void seriesSum(mpfr_t out, double a, double b, double x, mpfr_prec_t prec) {
    Big sum(prec), term(prec), y(prec), power(prec), rg(prec), tiny(prec);
    mpfr_set_zero(sum.v, 1);
    mpfr_set_ui(power.v, 1, MPFR_RNDN);  // (-x)^n
    double maxLog2 = -1e300;
    for (long n = 0;; ++n) {
        // y = a n + b, exactly from the doubles (prec >= 200 bits holds it exactly).
        mpfr_set_d(y.v, a, MPFR_RNDN);
        mpfr_mul_si(y.v, y.v, n, MPFR_RNDN);
        mpfr_add_d(y.v, y.v, b, MPFR_RNDN);
        reciprocalGamma(rg.v, y.v);
        mpfr_mul(term.v, power.v, rg.v, MPFR_RNDN);
        mpfr_add(sum.v, sum.v, term.v, MPFR_RNDN);
        if (!mpfr_zero_p(term.v)) {
            const double l2 = static_cast<double>(mpfr_get_exp(term.v));
            if (l2 > maxLog2) maxLog2 = l2;
            // Stop once terms are far below both the largest term and the
            // working precision, and past the peak: the ratio of consecutive terms is
            // about x / (a n + b)^a, below 1 once a log(a n + b) > log x.
            const double na = static_cast<double>(n) * a + b;
            if (l2 < maxLog2 - static_cast<double>(prec) - 10 && na > 2 &&
                std::log(x > 0 ? x : 1e-300) < a * std::log(na) - 0.01)
                break;
        }
        if (x == 0 && n > 0) break;
        mpfr_mul_d(power.v, power.v, -x, MPFR_RNDN);
        if (n > 10000000) {
            std::fprintf(stderr, "series did not converge at a=%g b=%g x=%g\n", a, b, x);
            std::exit(1);
        }
    }
    mpfr_set(out, sum.v, MPFR_RNDN);
}

// Precision for the series: the largest term is about exp(x^(1/a)) (times a
// power), the result is at least about 2^-(x^(1/a)...) in the worst case, so
// twice the largest term's binary exponent plus a margin.
mpfr_prec_t seriesPrecision(double a, double x) {
    const double peak = x > 0 ? std::pow(x, 1.0 / a) : 0.0;
    return static_cast<mpfr_prec_t>(256 + 3.0 * peak * 1.4427 + 40 * std::fabs(std::log(a)));
}

// Asymptotic sum if its rigorous remainder bound is below 2^-90 |sum|; returns false otherwise.
bool asymptoticSum(mpfr_t out, double a, double b, double x) {
    if (a >= 1 || x <= 1) return false;
    const mpfr_prec_t prec = 256;
    Big sum(prec), term(prec), y(prec), rg(prec), xp(prec), bound(prec), m(prec), absSum(prec);
    mpfr_set_zero(sum.v, 1);
    mpfr_set_d(xp.v, x, MPFR_RNDN);  // x^k
    if (a <= 0.5) {
        mpfr_set_ui(m.v, 1, MPFR_RNDN);
    } else {
        mpfr_const_pi(m.v, MPFR_RNDN);
        mpfr_mul_d(m.v, m.v, a, MPFR_RNDN);
        mpfr_sin(m.v, m.v, MPFR_RNDN);
    }
    for (long k = 1; k < 100000; ++k) {
        mpfr_set_d(y.v, a, MPFR_RNDN);
        mpfr_mul_si(y.v, y.v, -k, MPFR_RNDN);
        mpfr_add_d(y.v, y.v, b, MPFR_RNDN);  // b - a k
        reciprocalGamma(rg.v, y.v);
        mpfr_div(term.v, rg.v, xp.v, MPFR_RNDN);
        if (k % 2 == 0) mpfr_neg(term.v, term.v, MPFR_RNDN);
        mpfr_add(sum.v, sum.v, term.v, MPFR_RNDN);
        mpfr_mul_d(xp.v, xp.v, x, MPFR_RNDN);  // x^(k+1)
        // bound = Gamma(a (k+1) - b + 1) / (pi m x^(k+1))
        mpfr_set_d(y.v, a, MPFR_RNDN);
        mpfr_mul_si(y.v, y.v, k + 1, MPFR_RNDN);
        mpfr_sub_d(y.v, y.v, b, MPFR_RNDN);
        mpfr_add_ui(y.v, y.v, 1, MPFR_RNDN);
        if (mpfr_sgn(y.v) <= 0) continue;
        mpfr_gamma(bound.v, y.v, MPFR_RNDN);
        mpfr_div(bound.v, bound.v, xp.v, MPFR_RNDN);
        mpfr_div(bound.v, bound.v, m.v, MPFR_RNDN);
        mpfr_const_pi(y.v, MPFR_RNDN);
        mpfr_div(bound.v, bound.v, y.v, MPFR_RNDN);
        mpfr_abs(absSum.v, sum.v, MPFR_RNDN);
        if (mpfr_zero_p(absSum.v)) continue;
        mpfr_mul_2si(absSum.v, absSum.v, -90, MPFR_RNDN);
        if (mpfr_cmp(bound.v, absSum.v) < 0) {
            mpfr_set(out, sum.v, MPFR_RNDN);
            return true;
        }
        // Past the smallest bound the expansion only gets worse.
        if (static_cast<double>(k) * a > std::pow(x, 1.0 / a) + 10) return false;
    }
    return false;
}

}  // namespace

int main() {
    const std::vector<double> alphas = {0.02, 0.05, 0.1,  0.2,   0.3,   0.4,      0.5,
                                        0.6,  0.7,  0.75, 0.8,   0.9,   0.95,     0.99,
                                        0.999, 0.99999, 1 - 1e-8, 1.0};
    const std::vector<double> xs = {0,    1e-12, 1e-6, 1e-3, 0.01, 0.05, 0.1, 0.2,  0.3,  0.5,
                                    0.7,  0.9,   1,    1.1,  1.25, 1.5,  2,   2.5,  3,    4,
                                    5,    6,     7,    8,    10,   12,   15,  20,   25,   30,
                                    40,   50,    70,   100,  150,  200,  300, 500,  700,  1e3,
                                    3e3,  1e4,   1e5,  1e6,  1e7,  1e8};
    std::printf("# E_{alpha,beta}(-x) in MPFR (fit/reference/mlfReference.cpp); >= 25 correct digits\n");
    std::printf("alpha\tbeta\tx\tE\tmethod\n");
    for (double a : alphas) {
        const std::vector<double> betas = {1.0, 0.0, a, 0.5, 2.0};
        for (std::size_t ib = 0; ib < betas.size(); ++ib) {
            const double b = betas[ib];
            if (ib == 2 && a == 1.0) continue;  // beta = alpha = 1 is beta = 1
            for (double x : xs) {
                // At alpha = 1 no asymptotic bound holds (the pole at s = -x) and
                // the series would need ~4 x bits: stop where e^-x leaves the double range.
                if (a == 1.0 && x > 700) continue;
                Big result(200);
                const char* method = "asymptotic";
                if (!asymptoticSum(result.v, a, b, x)) {
                    method = "series";
                    const mpfr_prec_t p = seriesPrecision(a, x);
                    Big s1(p), s2(p + 128), diff(p + 128);
                    seriesSum(s1.v, a, b, x, p);
                    seriesSum(s2.v, a, b, x, p + 128);
                    mpfr_sub(diff.v, s1.v, s2.v, MPFR_RNDN);
                    mpfr_abs(diff.v, diff.v, MPFR_RNDN);
                    mpfr_mul_2si(diff.v, diff.v, 90, MPFR_RNDN);
                    if (!mpfr_zero_p(s2.v) && mpfr_cmpabs(diff.v, s2.v) > 0) {
                        std::fprintf(stderr, "precision check failed at a=%g b=%g x=%g\n", a, b, x);
                        return 1;
                    }
                    mpfr_set(result.v, s2.v, MPFR_RNDN);
                }
                // Below the double range the value is not a test point.
                if (mpfr_zero_p(result.v) || mpfr_get_exp(result.v) < -1000) continue;
                std::printf("%.17g\t%.17g\t%.17g\t", a, b, x);
                mpfr_printf("%.25Re", result.v);
                std::printf("\t%s\n", method);
            }
        }
    }
    return 0;
}
