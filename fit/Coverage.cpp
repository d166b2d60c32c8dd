#include "Coverage.h"

#include <cmath>
#include <stdexcept>

#include "Statistics.h"

namespace tapsim {

Coverage coverageOf(const std::vector<SetFit>& sets, double reference) {
    if (sets.size() < 2) throw std::invalid_argument("coverage: at least 2 sets of runs are needed");
    Coverage c;
    c.sets = static_cast<int>(sets.size());
    std::vector<double> values;
    for (const auto& s : sets) values.push_back(s.value);
    int covered = 0;
    for (const auto& s : sets) {
        if (std::isnan(s.quotedError)) continue;
        ++c.quoted;
        c.meanQuoted += s.quotedError;
        if (std::abs(s.value - reference) <= s.quotedError) ++covered;
    }
    c.spread = standardDeviation(values);
    c.spreadError = c.spread / std::sqrt(2.0 * (c.sets - 1));
    c.meanQuoted = c.quoted > 0 ? c.meanQuoted / c.quoted : std::nan("");
    c.coverage = c.quoted > 0 ? static_cast<double>(covered) / c.quoted : std::nan("");
    return c;
}

}  // namespace tapsim
