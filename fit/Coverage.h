// Whether quoted errors mean what they claim: fits of disjoint sets of runs
// against the fit of all of them.
//
// Each of K disjoint sets of runs is fitted on its own; the spread of the K
// fitted values (their sample standard deviation) is the measured error of a
// fit of one set, to set beside the errors each fit quotes. The coverage of a
// quoted error is the fraction of the sets whose value lies within one quoted
// error of the reference (the fit of all runs): about 0.68 for an honest
// error of normal scatter (the reference shares 1/K of its runs with each set,
// which raises the coverage a little). Neither needs the true value.
#pragma once

#include <vector>

namespace tapsim {

struct SetFit {
    double value, quotedError;  // quotedError NaN: none (a parameter held fixed in that set's fit)
};

struct Coverage {
    int sets = 0;             // values
    double spread = 0;        // sample standard deviation of the values
    double spreadError = 0;   // its standard error for normal scatter: spread / sqrt(2 (K - 1))
    int quoted = 0;           // sets with a quoted error
    double meanQuoted = 0;    // mean of those errors (NaN if none)
    double coverage = 0;      // fraction of those with |value - reference| <= quoted error (NaN if none)
};

// Throws std::invalid_argument for fewer than 2 sets.
Coverage coverageOf(const std::vector<SetFit>& sets, double reference);

}  // namespace tapsim
