#include "Statistics.h"

#include <cmath>
#include <utility>

namespace tapsim {

namespace {
// The mean of a non-empty sample and the sum of the squared deviations from it.
std::pair<double, double> meanAndSquares(const std::vector<double>& sample) {
    double mean = 0.0;
    for (double x : sample) mean += x;
    mean /= static_cast<double>(sample.size());
    double ss = 0.0;
    for (double x : sample) ss += (x - mean) * (x - mean);
    return {mean, ss};
}
}  // namespace

Estimate meanWithError(const std::vector<double>& sample) {
    const double n = static_cast<double>(sample.size());
    if (sample.empty()) return {std::nan(""), std::nan("")};
    const auto [mean, ss] = meanAndSquares(sample);
    if (sample.size() < 2) return {mean, std::nan("")};
    return {mean, std::sqrt(ss / (n - 1.0) / n)};
}

double standardDeviation(const std::vector<double>& sample) {
    if (sample.size() < 2) return std::nan("");
    return std::sqrt(meanAndSquares(sample).second / static_cast<double>(sample.size() - 1));
}

}  // namespace tapsim
