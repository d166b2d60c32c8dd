// Work-precision benchmark of E_{alpha,beta}: maximum relative error against
// the MPFR table versus run time per evaluation, for our method at several
// tolerances and for the plain power series. Prints evaluations per second;
// never fails on time. Writes figures/mlf_work_precision.tsv (argument 1).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "AtomicFile.h"
#include "MittagLeffler.h"

namespace {

struct Row {
    double alpha, beta, x;
    long double value;
};

// The plain series sum_n (-x)^n / Gamma(a n + b), summed until the terms are
// below 1e-17 of the largest one (the method the contour replaces).
double plainSeries(double a, double b, double x) {
    double sum = 0.0, largest = 0.0;
    for (int n = 0; n < 100000; ++n) {
        const double y = a * n + b;
        const double term = (n % 2 ? -1.0 : 1.0) * std::pow(x, n) * tapsim::reciprocalGamma(y);
        if (!std::isfinite(term)) return term;
        sum += term;
        largest = std::max(largest, std::fabs(term));
        if (n > 2 && y > 2 && std::fabs(term) < 1e-17 * largest && a * std::log(y) > std::log(x)) break;
    }
    return sum;
}

}  // namespace

int main(int argc, char** argv) {
    std::ifstream in(TAPSIM_MLF_REFERENCE);
    std::vector<Row> rows;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line.rfind("alpha", 0) == 0) continue;
        std::istringstream s(line);
        Row r{};
        std::string v;
        s >> r.alpha >> r.beta >> r.x >> v;
        r.value = std::stold(v);
        if (r.beta == 1.0 && r.x <= 1e4) rows.push_back(r);  // E_alpha, the fitted function
    }
    // The workload of a fit: one alpha, z = -(t/tau)^alpha for t = 1..1000.
    const double alpha = 0.6, tau = 30.0;
    std::vector<double> zs;
    for (int t = 1; t <= 1000; ++t) zs.push_back(-std::pow(t / tau, alpha));
    const int repeats = 1000;

    std::ostringstream tsv;
    tsv << "# Work-precision of E_alpha(z) (tests/fit/fit_bench.cpp)\n"
        << "# max_rel_error: over the MPFR table rows with beta = 1, x <= 1e4;"
        << " ns_per_eval: fit workload alpha = 0.6, z = -(t/30)^0.6, t = 1..1000\n"
        << "method\ttolerance\tmax_rel_error\tns_per_eval\n";
    auto report = [&](const char* method, double tol, double err, double ns) {
        std::printf("%-8s tol %-8.0e max rel error %.2e  %8.1f ns/eval  %.3g evals/s\n", method, tol, err, ns,
                    1e9 / ns);
        char buf[200];
        std::snprintf(buf, sizeof buf, "%s\t%.0e\t%.3e\t%.2f\n", method, tol, err, ns);
        tsv << buf;
    };
    volatile double sink = 0.0;
    for (double tol : {1e-3, 1e-5, 1e-7, 1e-9, 1e-11, 1e-13, 1e-15}) {
        double worst = 0.0;
        for (const auto& r : rows) {
            const double v = tapsim::MittagLeffler(r.alpha, r.beta, tol)(-r.x);
            worst = std::max(worst, static_cast<double>(std::fabs((v - r.value) / r.value)));
        }
        const tapsim::MittagLeffler e(alpha, 1.0, tol);
        const auto t0 = std::chrono::steady_clock::now();
        for (int k = 0; k < repeats; ++k)
            for (double z : zs) sink = sink + e(z);
        const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
                          (repeats * static_cast<double>(zs.size()));
        report("ours", tol, worst, ns);
    }
    {
        double worst = 0.0;
        for (const auto& r : rows) {
            const double v = plainSeries(r.alpha, r.beta, r.x);
            const double err = std::isfinite(v) ? static_cast<double>(std::fabs((v - r.value) / r.value)) : 1e300;
            worst = std::max(worst, std::min(err, 1e300));
        }
        const auto t0 = std::chrono::steady_clock::now();
        const int seriesRepeats = 20;
        for (int k = 0; k < seriesRepeats; ++k)
            for (double z : zs) sink = sink + plainSeries(alpha, 1.0, -z);
        const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
                          (seriesRepeats * static_cast<double>(zs.size()));
        report("series", 0.0, worst, ns);
    }
    if (argc > 1) tapsim::writeFileAtomically(argv[1], tsv.str());
    return 0;
}
