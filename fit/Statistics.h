// The mean of a sample and its standard error, one convention everywhere:
// the error is the sample standard deviation over sqrt(n), NaN for a sample
// of one (which says nothing of its spread), and the mean NaN for none.
#pragma once

#include <limits>
#include <vector>

namespace tapsim {

// (NaN, NaN: not measured)
struct Estimate {
    double value = std::numeric_limits<double>::quiet_NaN(), error = std::numeric_limits<double>::quiet_NaN();
};

Estimate meanWithError(const std::vector<double>& sample);

}  // namespace tapsim
