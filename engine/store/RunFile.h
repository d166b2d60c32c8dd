// A run: one SQLite file holding one compaction run of one scene (formats
// "tapsim-run/1" for equal disks and "tapsim-run/2" for a mixture, which
// adds the table of its bodies; documented in data/README.md).
//
// Tables
//   run        key/value: format, model_version, scene (canonical JSON),
//              run_index, seed
//   taps       one row per complete tap (tap -1: the packing settled from
//              rest; 0: the zero tap; then 1, 2, ...): its statistics
//   snapshots  disk positions at the taps the scene keeps
//   state      one row: the last complete tap and its positions (what a
//              resumed `tap` starts from)
//   bodies     (format 2) radius, mass, moment of inertia and species of
//              each disk, in the order of the positions
//   frames     (scenes with "frames") the positions of one tap's settling
//              at fixed spans of simulated time
//   timings    CPU seconds and host of every tap: NOT part of the results
// Positions are blobs of N (x, y) pairs of little-endian IEEE-754 doubles.
// Every tap is written in one transaction; a new run file is written under a
// temporary name and renamed when its first taps are in.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "Packing.h"
#include "SceneFile.h"
#include "Settler.h"
#include "Vec2.h"

namespace tapsim {

class Database;

// The format of a run of equal disks (whose bodies the scene gives) and of a
// mixture's (whose bodies were drawn at insertion).
inline constexpr const char* kRunFormat = "tapsim-run/1";
inline constexpr const char* kMixtureRunFormat = "tapsim-run/2";

struct TapRecord {
    int tap = 0;  // -1: settled from rest, 0: zero tap
    double xi = 0;
    SettleStats stats;
    double comHeight = 0;   // mean centre height after settling, L
    double cpuSeconds = 0;  // timing only: kept out of the results
    Frames frames;          // the scene's frames, if this is their tap
};

class RunFile {
public:
    // Opens an existing run file. InputError if it is missing, not SQLite,
    // not a tapsim run file, its run keys are damaged (run_index and seed
    // must be decimal integers, the seed that of the run index), its taps
    // table is not every tap from -1 or a snapshot is of a tap beyond it.
    explicit RunFile(const std::string& path);
    ~RunFile();
    RunFile(const RunFile&) = delete;
    RunFile& operator=(const RunFile&) = delete;
    RunFile(RunFile&& other) noexcept;

    // Starts a new run at `path`: everything goes to "<path>.tmp" until
    // publish() renames it. InputError if `path` exists already.
    static RunFile create(const std::string& path, const SceneFile& scene, int runIndex, std::uint64_t seed);
    void publish();

    const std::string& path() const { return path_; }
    const SceneFile& scene() const { return scene_; }
    int runIndex() const { return runIndex_; }
    std::uint64_t seed() const { return seed_; }
    std::string modelVersion() const;
    // An archive entry (`archive pack`: per-tap observables, positions only
    // at some taps) holds its packing record, JSON, under run key "archive";
    // empty for a complete run file. Such a file is read, never continued or
    // analysed.
    const std::string& archiveRecord() const { return archive_; }

    // Appends a complete tap in one transaction: its row, its snapshot if the
    // scene keeps that tap, the state and the timing. InputError, writing
    // nothing, if the state is no longer tap record.tap - 1 (another process
    // appended taps meanwhile). An analysis the file holds (analysisTables())
    // is deleted in the same transaction.
    // Tap -1 of a mixture also writes its bodies.
    void appendTap(const TapRecord& record, const DiskSet& disks);

    // The last complete tap (the state's, which must be the last of the taps
    // table: InputError otherwise); -2 if the file holds no tap.
    int lastTap() const;
    // Its disks at rest (positions and bodies), checked (checkedPacking);
    // InputError naming what is wrong otherwise.
    DiskSet stateDisks() const;
    // The taps of its snapshots, in order; InputError for one its scene
    // does not keep.
    std::vector<int> keptTaps() const;
    // The tables of an analysis made in the file (`analyse RUN.db`: the
    // analysis_* tables), of the taps it held then.
    std::vector<std::string> analysisTables() const;
    // Checked like stateDisks(); InputError if the tap was not kept.
    std::vector<Vec2> snapshot(int tap) const;
    // The frames of the scene's frames tap (engine/Settler.h), each checked
    // like a snapshot; none if the scene takes none or that tap is not done.
    Frames frames() const;
    // The pile at these positions (a snapshot's or the state's): the run's
    // bodies and species, the scene's box.
    Packing packing(std::vector<Vec2> positions) const;

    // Per tap, the mean over taps 1 .. lastTap() of the events and of each
    // stopping path's counts (the taps table's columns, by name); empty
    // before tap 1.
    std::vector<std::pair<std::string, double>> stoppingPaths() const;

    // SHA-256 over the results (tables run, taps, snapshots, state, row by
    // row in key order, every value with its type); timings are left out.
    std::string resultsDigest() const;

private:
    RunFile(const std::string& path, const std::string& openPath, bool create);
    void exec(const std::string& sql) const;
    std::string metaValue(const std::string& key) const;
    // A run key holding a decimal integer in [0, max]; InputError otherwise.
    std::uint64_t storedInteger(const std::string& key, std::uint64_t max) const;
    // The bodies and species: the bodies table's (a mixture), else the scene's equal disks.
    void readBodies();

    std::string path_;      // the name it is known by
    std::string openPath_;  // the file open now (path_ or its .tmp)
    std::unique_ptr<Database> db_;
    SceneFile scene_;
    int runIndex_ = 0;
    std::uint64_t seed_ = 0;
    std::string archive_;
    std::vector<Body> bodies_;  // read when the file is opened (format 2) or the scene's equal ones
    std::vector<int> species_;
    Geometry geometry_;  // the scene's box (geometryOf), made once
};

// Decodes a stored packing of `scene` with these bodies in its box and checks it: N
// disks, finite, inside the box (x in [0, width) between periodic sides), no
// overlap with each other (across the seam too) or with a rough floor's
// disks beyond kPackingTolerance d. InputError naming `where`, the disk and
// what is wrong otherwise.
std::vector<Vec2> checkedPacking(const std::string& blob, const Scene& scene, const std::vector<Body>& bodies,
                                 const Geometry& box, const std::string& where);

// Little-endian encoding of positions, as stored.
std::string encodePositions(const std::vector<Vec2>& positions);
std::vector<Vec2> decodePositions(const std::string& blob, const std::string& where);

}  // namespace tapsim
