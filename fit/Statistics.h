// The mean of a sample and its standard error, one convention everywhere:
// the error is the sample standard deviation over sqrt(n), NaN for a sample
// of one (which says nothing of its spread), and the mean NaN for none. The
// sample standard deviation itself (a bootstrap error, the spread of fits)
// is NaN for fewer than two values likewise.
#pragma once

#include <limits>
#include <vector>

namespace tapsim {

// (NaN, NaN: not measured)
struct Estimate {
    double value = std::numeric_limits<double>::quiet_NaN(), error = std::numeric_limits<double>::quiet_NaN();
};

Estimate meanWithError(const std::vector<double>& sample);

// sqrt(sum (x - mean)^2 / (n - 1)); NaN for fewer than two values.
double standardDeviation(const std::vector<double>& sample);

}  // namespace tapsim
