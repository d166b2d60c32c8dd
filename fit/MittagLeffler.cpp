#include "MittagLeffler.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <stdexcept>
#include <string>

#include <gsl/gsl_sf_gamma.h>
#include <gsl/gsl_sf_psi.h>

#include "GslStatus.h"

namespace tapsim {

namespace {

using Complex = std::complex<double>;
constexpr double pi = std::numbers::pi;

// Above this alpha the contour integral cancels like e^x (1 - alpha)^-1
// against its result (a near-pole behind the branch cut), which its
// conditioning estimate does not see; there the real integral is used for
// x >= realIntegralNearOneFrom where contourErrorPerCondition e^x/(1 - alpha)
// exceeds the tolerance.
constexpr double realIntegralAlpha = 0.9;
constexpr double realIntegralNearOneFrom = 0.5;

// The power series is used for x <= seriesUpTo, with seriesTerms terms:
// 0.1^20 = 1e-20 bounds the truncation relative to the result, and the
// terms decrease from the first, so nothing cancels.
constexpr double seriesUpTo = 0.1;
constexpr int seriesTerms = 21;

// Measured: the contour's relative rounding error is below
// contourErrorPerCondition * kappa, kappa = sum |terms| / |result|.
constexpr double contourErrorPerCondition = 2e-15;

// Upper bound on the bisections of the adaptive real integral.
constexpr int maxBisections = 3000;

// 1/z for z = x + p with x >= 0, without overflow of |z|^2 for large x.
Complex reciprocalOfSum(double x, Complex p) {
    if (x > 1.0) {
        const double ix = 1.0 / x;
        const double re = 1.0 + p.real() * ix, im = p.imag() * ix;
        const double n = ix / (re * re + im * im);
        return {re * n, -im * n};
    }
    const double re = x + p.real(), im = p.imag();
    const double n = 1.0 / (re * re + im * im);
    return {re * n, -im * n};
}

// sin and cos of pi a u for u in [0, 1], given u and 1 - u, each exact where
// it is the small one: the angle near pi is rewritten as pi - pi (eps + a (1-u)),
// eps = 1 - a, so sin keeps its relative accuracy there.
struct SinCos {
    double sin, cos;
};
SinCos sinCosPiA(double a, double eps, double u, double oneMinusU) {
    if (a * u <= 0.5) {
        const double phi = pi * a * u;
        return {std::sin(phi), std::cos(phi)};
    }
    const double c = pi * (eps + a * oneMinusU);  // pi - pi a u
    return {std::sin(c), -std::cos(c)};
}

// Gauss-Kronrod 7/15 nodes on [-1, 1] (the Kronrod extension of the
// 7-point Gauss-Legendre rule; every other node is a Gauss node).
constexpr double kronrodNode[8] = {0.991455371120812639206854697526329,
                                   0.949107912342758524526189684047851,
                                   0.864864423359769072789712788640926,
                                   0.741531185599394439863864773280788,
                                   0.586087235467691130294144845693013,
                                   0.405845151377397166906606412076961,
                                   0.207784955007898467600689403773245,
                                   0.0};
constexpr double kronrodWeight[8] = {0.022935322010529224963732008058970,
                                     0.063092092629978553290700663189204,
                                     0.104790010322250183839876322541518,
                                     0.140653259715525918745189590510238,
                                     0.169004726639267902826583426598550,
                                     0.190350578064785409913256402421014,
                                     0.204432940075298892414161999234649,
                                     0.209482141084727828012999174891714};
constexpr double gaussWeight[4] = {0.129484966168869693270611432679082,
                                   0.279705391489276667901467771423780,
                                   0.381830050505118944950369775488975,
                                   0.417959183673469387755102040816327};

// The integrand of the real integral (header, method 2) and its partial
// derivatives in x, a and b, at the point s (given as s and t = 1 - s).
struct RealIntegrand {
    double a, b, eps, x, sinPiB;
    bool derivatives;

    void operator()(double s, double t, double out[4]) const {
        const SinCos num = sinCosPiA(a, eps, t, s);  // angle pi a (1 - s)
        const SinCos den = sinCosPiA(a, eps, s, t);  // angle pi a s
        out[0] = out[1] = out[2] = out[3] = 0.0;
        if (num.sin <= 0.0 || den.sin <= 0.0) return;  // an end point: the integrand vanishes
        const double logQ = std::log(x * num.sin / den.sin) / a;
        if (logQ > 709.0) return;  // e^-q underflows
        const double q = std::exp(logQ);
        // R = sin(pi (b - a s)) / sin(pi a s); exact for b = 1 and b = 0.
        double ratio;
        if (b == 1.0) {
            ratio = 1.0;
        } else if (b == 0.0) {
            ratio = -1.0;
        } else if (b == a) {
            ratio = num.sin / den.sin;
        } else {
            ratio = std::sin(pi * (b - a * s)) / den.sin;
        }
        const double base = std::exp(-q + (1.0 - b) * logQ);  // e^-q q^(1-b)
        // Where e^-q q^(1-b) underflows, so do all four integrands (avoids 0 * inf).
        if (base == 0.0) return;
        out[0] = base * ratio;
        if (!derivatives) return;
        out[1] = out[0] * (1.0 - b - q) / (a * x);
        const double dLogQdA =
            (-logQ + pi * t * num.cos / num.sin - pi * s * den.cos / den.sin) / a;
        const double dRatiodA = -pi * s * sinPiB / (den.sin * den.sin);
        out[2] = base * ((1.0 - b - q) * dLogQdA * ratio + dRatiodA);
        // cos(pi (b - a s)), exact in the same three cases.
        const double cosBAS = b == 1.0   ? -den.cos
                              : b == 0.0 ? den.cos
                              : b == a   ? num.cos
                                         : std::cos(pi * (b - a * s));
        out[3] = base * (-logQ * ratio + pi * cosBAS / den.sin);
    }
};

struct Panel {
    double lo, hi;   // in the variable u (u = s on the first half, u = 1 - s on the second)
    bool mirrored;   // u = 1 - s
    double sum[4];   // Kronrod estimates
    double error;    // |Kronrod - Gauss| of the value
    bool operator<(const Panel& o) const { return error < o.error; }
};

Panel integratePanel(const RealIntegrand& f, double lo, double hi, bool mirrored) {
    Panel p{lo, hi, mirrored, {0, 0, 0, 0}, 0.0};
    const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    double gauss = 0.0;
    for (int i = 0; i < 8; ++i) {
        const int signs = i == 7 ? 1 : 2;
        for (int side = 0; side < signs; ++side) {
            const double u = side == 0 ? mid - half * kronrodNode[i] : mid + half * kronrodNode[i];
            // The small one of u and 1 - u is exact (u lies in [0, 1/2]).
            const double other = 1.0 - u;
            double v[4];
            if (mirrored) f(other, u, v);
            else f(u, other, v);
            for (int j = 0; j < 4; ++j) p.sum[j] += kronrodWeight[i] * v[j];
            if (i % 2 == 1) gauss += gaussWeight[i / 2] * v[0];
        }
    }
    for (double& s : p.sum) s *= half;
    p.error = std::fabs(p.sum[0] - half * gauss);
    return p;
}

}  // namespace

double reciprocalGamma(double y) {
    useGslStatusCodes();
    if (y <= 0.0 && y == std::floor(y)) return 0.0;
    return gsl_sf_gammainv(y);
}

double reciprocalGammaDerivative(double y) {
    useGslStatusCodes();
    if (y <= 0.0 && y == std::floor(y)) {
        // Near y = -n, Gamma(y) ~ (-1)^n / (n! (y + n)), so (1/Gamma)' = (-1)^n n!.
        const double n = -y;
        const double f = gsl_sf_gamma(n + 1.0);
        return std::fmod(n, 2.0) == 0.0 ? f : -f;
    }
    return -gsl_sf_psi(y) * gsl_sf_gammainv(y);
}

MittagLeffler::MittagLeffler(double alpha, double beta, double tolerance)
    : alpha_(alpha), beta_(beta), tolerance_(tolerance) {
    if (!(alpha > 0.0 && alpha <= 1.0))
        throw std::domain_error("Mittag-Leffler: alpha must be in (0, 1], got " + std::to_string(alpha));
    if (!(beta >= 0.0 && beta <= 2.0))
        throw std::domain_error("Mittag-Leffler: beta must be in [0, 2], got " + std::to_string(beta));
    if (!(tolerance >= 1e-16 && tolerance <= 1e-2))
        throw std::domain_error("Mittag-Leffler: tolerance must be in [1e-16, 1e-2], got " +
                                std::to_string(tolerance));
    rgammaBeta_ = reciprocalGamma(beta);
    rgammaBetaMinusA_ = reciprocalGamma(beta - alpha);
    // (At alpha = 1 the pole s = -x lies on the cut: only the contour applies.)
    realIntegralValid_ = alpha < 1.0 && beta < 1.0 + alpha;
    for (int n = 0; n < seriesTerms; ++n) {
        const double y = alpha * n + beta;
        seriesCoefficient_.push_back(reciprocalGamma(y));
        seriesCoefficientDerivative_.push_back(reciprocalGammaDerivative(y));
    }

    // Parabolic contour s(u) = mu (1 + i u)^2. The trapezoidal error decays like
    // e^(-2 pi N / 3) for mu ~ N, h ~ 1/N (Weideman & Trefethen 2007); the
    // constants below were tuned against the MPFR table (smaller mu than theirs,
    // which keeps the e^mu rounding amplification low).
    const int n = static_cast<int>(std::ceil(std::log(1.0 / tolerance) / 2.0)) + 5;
    const double mu = 0.225 * n, h = 3.2 / n;
    for (int k = 0; k <= n; ++k) {
        const Complex w(1.0, k * h);
        const Complex s = mu * w * w;
        const Complex logS = std::log(s);
        const Complex dsOverI = 2.0 * mu * w;
        const double factor = (k == 0 ? 1.0 : 2.0) * h / (2.0 * pi);
        weight_.push_back(factor * std::exp(s + (alpha - beta) * logS) * dsOverI);
        power_.push_back(std::exp(alpha * logS));
        logS_.push_back(logS);
    }
}

MittagLeffler::Method MittagLeffler::methodFor(double x) const {
    if (alpha_ == 1.0 && (beta_ == 0.0 || beta_ == 1.0 || beta_ == 2.0)) return Method::closedForm;
    if (x <= seriesUpTo) return Method::series;
    // Near alpha = 1 the contour's hidden cancellation grows like e^x/(1 - alpha):
    // the (much slower) real integral only where that would miss the tolerance.
    if (realIntegralValid_ && alpha_ > realIntegralAlpha && x >= realIntegralNearOneFrom &&
        (alpha_ >= 1.0 || contourErrorPerCondition * std::exp(x) / (1.0 - alpha_) > tolerance_))
        return Method::realIntegral;
    return Method::contour;
}

double MittagLeffler::operator()(double z) const {
    if (!(z <= 0.0))
        throw std::domain_error("Mittag-Leffler: z must be <= 0, got " + std::to_string(z));
    const double x = -z;
    switch (methodFor(x)) {
        case Method::closedForm: return closedForm(x).value;
        case Method::series: return series(x).value;
        case Method::realIntegral: return realIntegral(x, false).value;
        case Method::contour: break;
    }
    const ContourValue c = contourValue(x);
    if (c.wellConditioned || !realIntegralValid_) return c.value;
    return realIntegral(x, false).value;
}

MittagLefflerDerivatives MittagLeffler::withDerivatives(double z) const {
    if (!(z <= 0.0))
        throw std::domain_error("Mittag-Leffler: z must be <= 0, got " + std::to_string(z));
    const double x = -z;
    switch (methodFor(x)) {
        case Method::closedForm: return closedForm(x);
        case Method::series: return series(x);
        case Method::realIntegral: return realIntegral(x, true);
        case Method::contour: break;
    }
    const ContourValue c = contourValue(x);
    if (!c.wellConditioned && realIntegralValid_) return realIntegral(x, true);
    MittagLefflerDerivatives d = contourDerivatives(x);
    d.value = c.value;
    return d;
}

// sum_n (-x)^n / Gamma(a n + b) and its derivatives, for x <= seriesUpTo.
MittagLefflerDerivatives MittagLeffler::series(double x) const {
    MittagLefflerDerivatives d{0.0, 0.0, 0.0, 0.0};
    double power = 1.0;  // (-x)^n
    for (int n = 0; n < seriesTerms; ++n) {
        d.value += power * seriesCoefficient_[n];
        d.dalpha += n * power * seriesCoefficientDerivative_[n];
        d.dbeta += power * seriesCoefficientDerivative_[n];
        if (n + 1 < seriesTerms) d.dz += (n + 1) * power * seriesCoefficient_[n + 1];
        power *= -x;
    }
    return d;
}

// Three rewritings (header): the one whose sum of |terms| is smallest
// relative to its result, i.e. the one that cancels least.
MittagLeffler::ContourValue MittagLeffler::contourValue(double x) const {
    const bool small = x < 1.0;
    double plain = 0.0, plainAbs = 0.0, other = 0.0, otherAbs = 0.0;
    for (std::size_t k = 0; k < weight_.size(); ++k) {
        const Complex t = weight_[k] * reciprocalOfSum(x, power_[k]);
        plain += t.real();
        plainAbs += std::fabs(t.real());
        const double u = small ? (t / power_[k]).real() : (t * power_[k]).real();
        other += u;
        otherAbs += std::fabs(u);
    }
    double otherValue, otherCond;
    if (small) {
        otherValue = rgammaBeta_ - x * other;
        otherCond = (std::fabs(rgammaBeta_) + x * otherAbs) / std::fabs(otherValue);
    } else {
        otherValue = (rgammaBetaMinusA_ - other) / x;
        otherCond = (std::fabs(rgammaBetaMinusA_) + otherAbs) / std::fabs(otherValue * x);
    }
    const double plainCond = plainAbs / std::fabs(plain);
    const double value = otherCond < plainCond ? otherValue : plain;
    const double cond = std::min(otherCond, plainCond);
    // NaN-safe: a zero result gives cond = inf, which is not well conditioned.
    return {value, contourErrorPerCondition * cond <= tolerance_};
}

// d/dx [s^(a-b)/(s^a + x)] = -s^(a-b)/(s^a + x)^2,
// d/da = x log(s) s^(a-b)/(s^a + x)^2, d/db = -log(s) s^(a-b)/(s^a + x).
MittagLefflerDerivatives MittagLeffler::contourDerivatives(double x) const {
    double value = 0.0, dz = 0.0, da = 0.0, db = 0.0;
    for (std::size_t k = 0; k < weight_.size(); ++k) {
        const Complex r = reciprocalOfSum(x, power_[k]);
        const Complex t = weight_[k] * r;
        const Complex t2 = t * r;
        value += t.real();
        dz += t2.real();
        da += x * (t2 * logS_[k]).real();
        db -= (t * logS_[k]).real();
    }
    return {value, dz, da, db};
}

// Global adaptive Gauss-Kronrod on s in [0, 1/2] and 1 - s in [0, 1/2], each
// split where q = 1 (where the integrand changes from ~1 to ~0). Bisects the
// panel of largest error estimate until the sum of |K15 - G7| is below
// tolerance * |integral|.
MittagLefflerDerivatives MittagLeffler::realIntegral(double x, bool derivatives) const {
    const double a = alpha_, b = beta_;
    const RealIntegrand f{a, b, 1.0 - a, x, std::sin(pi * b), derivatives};
    // q(s) = 1 at pi a s = atan2(x sin(pi a), 1 + x cos(pi a)).
    const double sinPiA = std::sin(pi * (1.0 - a)), cosPiA = -std::cos(pi * (1.0 - a));
    const double theta = std::atan2(x * sinPiA, 1.0 + x * cosPiA);
    const double sSplit = theta / (pi * a);
    std::priority_queue<Panel> panels;
    double sum[4] = {0, 0, 0, 0}, error = 0.0;
    auto add = [&](double lo, double hi, bool mirrored) {
        if (!(hi > lo)) return;
        const Panel p = integratePanel(f, lo, hi, mirrored);
        for (int j = 0; j < 4; ++j) sum[j] += p.sum[j];
        error += p.error;
        panels.push(p);
    };
    // Initial panels, graded geometrically (ratio 4) toward the ends of each
    // half and toward the point q = 1, down to the smallest scale of the
    // integrand: the layers of width ~ (1 - a) min(x, 1/x) at the ends, which
    // the first Kronrod nodes of a long panel would not see.
    const double floor = 1e-2 * std::min(1.0 - a, 0.1) * std::min({x, 1.0 / x, 1.0});
    auto addGraded = [&](bool mirrored, double split) {
        std::vector<double> cuts = {0.0, 0.5};
        for (double u = 0.125; u > floor; u *= 0.25) cuts.push_back(u);
        if (split > 0.0 && split < 0.5) {
            cuts.push_back(split);
            for (double u = split * 0.25; u > floor && u > 0.0; u *= 0.25) cuts.push_back(u);
            for (double d = (0.5 - split) * 0.25; d > floor; d *= 0.25) cuts.push_back(split + d);
            for (double d = split * 0.5; d > split * 1e-3; d *= 0.25) cuts.push_back(split - d);
        }
        std::sort(cuts.begin(), cuts.end());
        cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
        for (std::size_t i = 0; i + 1 < cuts.size(); ++i) add(cuts[i], cuts[i + 1], mirrored);
    };
    addGraded(false, sSplit);
    addGraded(true, 1.0 - sSplit);
    for (int iter = 0; iter < maxBisections && error > tolerance_ * std::fabs(sum[0]); ++iter) {
        const Panel worst = panels.top();
        panels.pop();
        for (int j = 0; j < 4; ++j) sum[j] -= worst.sum[j];
        error -= worst.error;
        const double mid = 0.5 * (worst.lo + worst.hi);
        add(worst.lo, mid, worst.mirrored);
        add(mid, worst.hi, worst.mirrored);
    }
    // Sum again from the panels, so that the subtractions above leave no residue.
    for (double& v : sum) v = 0.0;
    while (!panels.empty()) {
        for (int j = 0; j < 4; ++j) sum[j] += panels.top().sum[j];
        panels.pop();
    }
    return {sum[0], -sum[1], sum[2], sum[3]};
}

MittagLefflerDerivatives MittagLeffler::closedForm(double x) const {
    const double e = std::exp(-x);
    const double inf = std::numeric_limits<double>::infinity();
    if (beta_ == 1.0) return {e, e, -inf, 0.0};
    if (beta_ == 0.0) return {-x * e, (1.0 - x) * e, inf, 0.0};
    // beta = 2: (1 - e^-x)/x; the derivatives from the contour (well conditioned here).
    const MittagLefflerDerivatives c = contourDerivatives(x);
    return {x == 0.0 ? 1.0 : -std::expm1(-x) / x, c.dz, c.dalpha, c.dbeta};
}

double mittagLeffler(double alpha, double beta, double z) { return MittagLeffler(alpha, beta)(z); }

}  // namespace tapsim
