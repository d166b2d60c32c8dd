#include "Statistics.h"

#include <cmath>

namespace tapsim {

Estimate meanWithError(const std::vector<double>& sample) {
    const double n = static_cast<double>(sample.size());
    if (sample.empty()) return {std::nan(""), std::nan("")};
    double mean = 0.0;
    for (double x : sample) mean += x;
    mean /= n;
    if (sample.size() < 2) return {mean, std::nan("")};
    double ss = 0.0;
    for (double x : sample) ss += (x - mean) * (x - mean);
    return {mean, std::sqrt(ss / (n - 1.0) / n)};
}

}  // namespace tapsim
