// An archive entry (format tapsim-archive/1, data/archive/README.md): an
// analysed run reduced to what the figures and a reader of the dataset need,
// the per-tap observables of every tap, pore histograms only at its
// histogram taps, positions and arch members only at its position taps. It is
// an SQLite file with the run file's table and column names (so RunFile and
// the stages read it like a run file), and its run key "archive" holds its
// record: the full run's results and analysis digests, the taps it keeps.
//
// This is the one definition of the format: which tables and columns an entry
// keeps at which taps (kArchived in ArchiveEntry.cpp), how it is packed, what
// a sound entry holds, and how a re-simulated run is compared with it.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace tapsim {

inline constexpr const char* kArchiveFormat = "tapsim-archive/1";

// What an entry is packed from. The tap lists are comma-separated taps T,
// ranges A:B or strided ranges A:B:S, inclusive, of taps -1 .. the run's last.
struct PackRequest {
    std::string runPath;        // a complete run file
    std::string analysisPath;   // its analysis file (analyse --out); "": the run file's own tables
    std::string scenePath;      // the planned scene, which the run must be of
    std::string out;            // the entry to write (whole, then renamed)
    std::string histogramTaps;  // the taps whose pore histograms are kept
    std::string positionTaps;   // the taps whose positions and arch members are kept
};

// Packs an entry. InputError (nothing written) unless the run is a complete
// run of the scene, analysed with the scene's analysis settings, with a pore
// histogram at every histogram tap and positions at every position tap.
void packEntry(const PackRequest& request);

// The record of an entry (as packEntry writes it), every key checked;
// InputError for a run file or a damaged record.
nlohmann::json entryRecord(const std::string& entryPath);

// The scene to re-simulate an entry with: its simulation, its analysis
// settings and its model; "runs" its run index + 1 (the entry does not
// record how many runs its scene has, and that does not change a run).
nlohmann::json entrySceneToResimulate(const std::string& entryPath);

// A re-simulated, analysed run against an entry, bit for bit at every
// archived row up to the run's last tap.
struct EntryComparison {
    int lastTap = 0;     // the run's
    std::string tables;  // the tables compared, comma-separated (the run's keys left out)
    std::string differ;  // those where values differ; empty if none
    // A run of the entry's full length is also compared by its digests.
    bool fullLength = false;
    bool resultsIdentical = false, analysisIdentical = false;
    bool identical() const { return differ.empty() && (!fullLength || (resultsIdentical && analysisIdentical)); }
};

// `analysisPath` as in PackRequest. InputError if the run is an entry, has
// more taps than the entry or lacks a table the entry holds.
EntryComparison compareWithEntry(const std::string& entryPath, const std::string& runPath,
                                 const std::string& analysisPath);

// What keeps an entry (its record: entryRecord) from being a whole run of a
// scene of `sceneTaps` taps (empty if nothing): every tap -1 .. sceneTaps in
// its taps table; every table of the observables its record asks for, the
// per-tap ones with every analysed tap 0 .. sceneTaps (analysis_mobility,
// whose mu(t) pairs t with t + 1, up to sceneTaps - 1) and the pore
// histograms every tap of its histogram taps, each tap with as many rows as
// the others (a row per cut-off, bin or region), no table a row at a tap it
// does not keep, and the arch members of each tap the disks_in_arches of
// analysis_arches.
std::string entryGap(const std::string& entryPath, const nlohmann::json& record, long sceneTaps);

}  // namespace tapsim
