// Reads of a run file beyond RunFile's: whether a file is one at all, and its
// timings (which are not part of its results).
#pragma once

#include <string>

namespace tapsim {

// True if `path` is an SQLite file with the tables of a run file (run and
// state): a simulation, which cannot be made again cheaply. An archive entry
// (no state) and a damaged or foreign file are none.
bool isRunFile(const std::string& path);

// The CPU time of a run's taps (its timings table).
struct RunTimings {
    double cpuSeconds = 0;  // the sum over its taps
    int lastTap = 0;        // the last tap timed
};

// InputError naming the tap if a cpu_seconds is not a number of seconds in
// [0, 1e12] (the file is damaged).
RunTimings readRunTimings(const std::string& path);

}  // namespace tapsim
