// The dataset's citation and provenance records: a DataCite-style
// datacite.json and an RO-Crate 1.1 ro-crate-metadata.json.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tapsim {

// One archived run as the metadata describe it.
struct EntrySummary {
    std::string name;            // file name in the archive's runs/ folder
    std::string compressedPath;  // where that file is now (size, SHA-256)
    std::string sceneName;       // data/scenes/<sceneName>.json, archive scenes/<sceneName>.json
    int runIndex = 0;
    std::uint64_t seed = 0;       // the run's seed
    std::uint64_t sceneSeed = 0;  // the scene's seed it derives from
    int lastTap = 0;
    double cpuSeconds = 0;
    std::string resultsDigest;
    std::string modelVersion;
};

// InputError unless `commit` is a commit id (no white space or quotes) and
// `date` a date YYYY-MM-DD, from 1970 on.
void checkDatasetOptions(const std::string& commit, const std::string& date);

// Writes outDir/datacite.json and outDir/ro-crate-metadata.json (each whole,
// then renamed). `commit` names the source that made the archive and `date`
// (YYYY-MM-DD) its date; the scene files are expected in outDir/scenes/.
void writeDatasetMetadata(const std::string& outDir, const std::string& commit, const std::string& date,
                          const std::vector<EntrySummary>& entries);

}  // namespace tapsim
