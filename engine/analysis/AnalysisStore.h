// The analysis tables in a run file (data/README.md, "Observables
// (analyse)"). This opens its own SQLite connection to the run file; the
// engine's tables are only read.
//
// Every write replaces exactly the tables of the observables it was given,
// with their analysis_settings rows, in ONE transaction (BEGIN IMMEDIATE:
// DROP, CREATE, INSERT, COMMIT): a process killed mid-way leaves the old
// tables, and a failed write leaves the file as it was.
#pragma once

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "Analysis.h"
#include "AnalysisSettings.h"
#include "ArchTracking.h"

namespace tapsim {

struct TapAnalysis {
    int tap = 0;
    PackingAnalysis packing;
};

// mu(t) for t = 0 .. last - 1 (Mobility.h), from taps.com_height.
struct MobilityRow {
    int tap = 0;
    double mobility = 0;  // d per tap
};

// taps.com_height of the taps t >= 0 in order, as (tap, L), of a run of
// disks of diameter d; InputError for a height that is not a finite number
// of at least d / 2 (no centre is below that).
std::vector<std::pair<int, double>> readComHeights(const std::string& runPath, double d);

// mu(t) for every t whose next tap t + 1 is in comHeights.
std::vector<MobilityRow> mobilitySeries(const std::vector<std::pair<int, double>>& comHeights, double d);

// rho(t) of a run (analysis_rho), as (tap, rho) in tap order; InputError if
// it holds none.
std::vector<std::pair<int, double>> readRhoSeries(const std::string& runPath);

// The taps first, first + step, ... up to last (step 0: every tap from first
// to last).
struct TapRange {
    long long first = 0, last = 0, step = 0;
};

// The pore settings a run was analysed with (its analysis_settings row of
// observable "pores", as stored), "" if none. These readers of the pores
// throw InputError asking whether `analyse` computed them when a table is
// missing or damaged.
std::string readPoreSettings(const std::string& runPath);

// The intensities xi the taps of `range` ran at (taps table).
std::set<double> tapIntensities(const std::string& runPath, const TapRange& range);

// The pore histograms (analysis_pore_histogram) of the taps of `range` the
// run holds: per tap, the count of each bin 0 .. kFreeVolumeBins - 1;
// InputError for a bin outside them.
std::map<long long, std::vector<long long>> readPoreHistograms(const std::string& runPath, const TapRange& range);

// Writes the tables of settings.observables: `taps` for the position-based
// ones, `mobility` for "mobility". diskCount is N (share of disks in arches).
void writeAnalysisTables(const std::string& runPath, const AnalysisSettings& settings,
                         const std::vector<TapAnalysis>& taps, const std::vector<MobilityRow>& mobility,
                         int diskCount);

// The arch members of one tap of a run of diskCount disks analysed for
// arches (analysis_arch_members), checked against the tap's counts in
// analysis_arches; InputError naming the file and tap if they are damaged.
ArchMembers readArchMembers(const std::string& runPath, int tap, int diskCount);

// Starts an analysis file of its own (analyse --out) at `path`, which must
// not exist: table analysed_run (key/value) names the run it analyses, by
// its file name ("run") and results digest ("results_digest",
// RunFile::resultsDigest); writeAnalysisTables then fills it.
void createAnalysisFile(const std::string& path, const std::string& runName, const std::string& resultsDigest);

// The results digest an analysis file names (createAnalysisFile); InputError
// if `path` is no analysis file.
std::string analysedResultsDigest(const std::string& path);

// SHA-256 over every analysis_* table in name order: its CREATE statement,
// then its rows ordered by all columns, each value encoded as in
// RunFile::resultsDigest (type byte, then 8 little-endian bytes or an 8-byte
// length and the bytes). Equal digests mean identical analysis tables. With
// `observables`, only their tables and analysis_settings rows count: tables a
// run holds from an earlier analysis with other observables are left out.
std::string analysisDigest(const std::string& runPath, const std::vector<std::string>& observables = {});

// The tables an observable writes (empty for an unknown name).
std::vector<std::string> analysisTablesOf(const std::string& observable);

}  // namespace tapsim
