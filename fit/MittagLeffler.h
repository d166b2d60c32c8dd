// The two-parameter Mittag-Leffler function on the negative real axis,
//
//   E_{alpha,beta}(z) = sum_{n>=0} z^n / Gamma(alpha n + beta),   z <= 0,
//
// for 0 < alpha <= 1 and 0 <= beta <= 2 (1/Gamma(0) = 0, so E_{alpha,0}(0) = 0),
// with its partial derivatives in z, alpha and beta. E_alpha = E_{alpha,1}.
//
// Method (no power series; see fit/README.md, "Mittag-Leffler function"):
// 1. Laplace inversion on a fixed parabolic contour (Weideman & Trefethen,
//    Math. Comp. 76 (2007) 1341; Garrappa, SIAM J. Numer. Anal. 53 (2015) 1350):
//      E_{a,b}(-x) = (1/2 pi i) int_C e^s s^(a-b) / (s^a + x) ds,
//      s(u) = mu (1 + i u)^2, trapezoidal rule u_k = k h, |k| <= N.
//    The nodes depend on (alpha, beta, tolerance) only, so one MittagLeffler
//    object evaluates many x at the cost of N + 1 complex divisions each.
//    To keep the relative error small where the integral cancels, the value is
//    taken from whichever of three exact rewritings is best conditioned:
//      E_{a,b}(-x) = I[s^(a-b) / (s^a + x)]
//                  = 1/Gamma(b) - x I[s^(-b) / (s^a + x)]                (small x)
//                  = (1/Gamma(b-a) - I[s^(2a-b) / (s^a + x)]) / x         (large x)
//    (the last two are the recurrence E_{a,b}(z) = 1/Gamma(b) + z E_{a,a+b}(z)).
// 2. Near alpha = 1 the contour integral cancels like e^x against its result
//    (for alpha = 1 the integrand has a pole at s = -x), so there, for x above
//    a threshold, the real integral (the Hankel contour collapsed onto the
//    negative axis and substituted r^a = x sin(pi a (1-s)) / sin(pi a s))
//      E_{a,b}(-x) = int_0^1 e^(-q) q^(1-b) sin(pi (b - a s)) / sin(pi a s) ds,
//      q(s) = [x sin(pi a (1 - s)) / sin(pi a s)]^(1/a),   valid for b < 1 + a,
//    is integrated by adaptive Gauss-Kronrod (7/15 points). Its integrand has
//    one sign for b in [a, 1] and for b = 0, so no digits cancel.
// 3. alpha = 1 with beta in {0, 1, 2}: closed forms z e^z, e^z, (e^z - 1)/z.
//
// Accuracy (measured against fit/reference/mlf_reference.tsv, see the tests):
// relative error below 1e-13 for beta in {0, 1, alpha} over alpha in
// [0.02, 1], -z in [0, 1e8] at the default tolerance 1e-13 (3.3e-15 at 1e-15,
// slower: more arguments go to the real integral). Other beta in [0, 2]
// work but E_{a,b} may change sign (b < a or b > 1), and near a zero only the
// absolute error is small; at alpha = 1 with beta not in {0, 1, 2} only the
// contour applies (about 5e-13). Derivatives serve Jacobians: dz and dalpha
// agree with finite differences to 3e-7 relative to max(|E|, |derivative|)
// (the adaptive real integral controls the error of the value only);
// dbeta only to 1e-4 at small alpha (the contour's log(s) factor converges
// slowly there; no fit uses dbeta).
#pragma once

#include <complex>
#include <vector>

namespace tapsim {

struct MittagLefflerDerivatives {
    double value;   // E_{alpha,beta}(z)
    double dz;      // dE/dz
    double dalpha;  // dE/dalpha at fixed z, beta
    double dbeta;   // dE/dbeta at fixed z, alpha
};

class MittagLeffler {
public:
    // Throws std::domain_error unless 0 < alpha <= 1, 0 <= beta <= 2 and
    // 1e-16 <= tolerance <= 1e-2. `tolerance` is the target relative error
    // of the contour and of the adaptive real integral.
    explicit MittagLeffler(double alpha, double beta = 1.0, double tolerance = 1e-13);

    // E_{alpha,beta}(z); throws std::domain_error for z > 0 or NaN.
    double operator()(double z) const;
    // Value and partial derivatives. At alpha = 1 the alpha-derivative is
    // the limit from below, which diverges (like log(1 - alpha)) for beta in
    // {0, 1}; it is returned as -infinity or +infinity there.
    MittagLefflerDerivatives withDerivatives(double z) const;

    double alpha() const { return alpha_; }
    double beta() const { return beta_; }
    // Number of contour nodes in the upper half plane plus one.
    int contourNodes() const { return static_cast<int>(weight_.size()); }

private:
    enum class Method { closedForm, series, contour, realIntegral };
    struct ContourValue {
        double value;
        bool wellConditioned;  // estimated rounding error within the tolerance
    };
    Method methodFor(double x) const;
    MittagLefflerDerivatives series(double x) const;
    ContourValue contourValue(double x) const;
    MittagLefflerDerivatives contourDerivatives(double x) const;
    MittagLefflerDerivatives realIntegral(double x, bool derivatives) const;
    MittagLefflerDerivatives closedForm(double x) const;

    double alpha_, beta_, tolerance_;
    double rgammaBeta_;        // 1/Gamma(beta)
    double rgammaBetaMinusA_;  // 1/Gamma(beta - alpha)
    bool realIntegralValid_;   // beta < 1 + alpha
    // 1/Gamma(alpha n + beta) and its derivative in its argument, n < seriesTerms.
    std::vector<double> seriesCoefficient_, seriesCoefficientDerivative_;
    // Node k: weight_[k] = (h / 2 pi) (2 - [k = 0]) e^s s'(u)/i s^(a-b),
    // power_[k] = s^a, logS_[k] = log s, at s = s(u_k).
    std::vector<std::complex<double>> weight_, power_, logS_;
};

// One-off evaluation (builds the nodes each call; prefer MittagLeffler for many z).
double mittagLeffler(double alpha, double beta, double z);

// 1/Gamma(y) for any real y (0 at y = 0, -1, -2, ...), and its derivative in y.
double reciprocalGamma(double y);
double reciprocalGammaDerivative(double y);

}  // namespace tapsim
