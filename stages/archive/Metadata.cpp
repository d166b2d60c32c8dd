#include "Metadata.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "AtomicFile.h"
#include "Errors.h"
#include "ModelVersion.h"
#include "Sha256.h"

namespace tapsim {
namespace {

using nlohmann::json;

const char* kTitle = "tapsim reproduction of a simulation study of granular compaction under vertical tapping: "
                     "archived runs at the study's scale";
// The study the archive reproduces, as CITATION.cff cites it (identifiers as
// text: the article number 061302 is no number, its leading 0 belongs to it).
struct StudyReference {
    const char* doi = "10.1103/PhysRevE.74.061302";
    const char* title = "Simulation study of granular compaction dynamics under vertical tapping";
    const char* journal = "Physical Review E";
    const char* volume = "74";
    const char* article = "061302";
    const char* year = "2006";
};
constexpr StudyReference kStudy;
const std::string kStudyUrl = std::string("https://doi.org/") + kStudy.doi;

struct Totals {
    std::size_t runs = 0;
    long taps = 0;
    double cpuSeconds = 0;
    std::set<std::string> models;
    std::map<std::string, std::size_t> runsPerScene;
};

Totals totalsOf(const std::vector<EntrySummary>& entries) {
    Totals t;
    for (const auto& e : entries) {
        ++t.runs;
        t.taps += e.lastTap;
        t.cpuSeconds += e.cpuSeconds;
        t.models.insert(e.modelVersion);
        ++t.runsPerScene[e.sceneName];
    }
    return t;
}

std::string modelList(const Totals& t) {
    std::string s;
    for (const auto& m : t.models) s += (s.empty() ? "" : ", ") + m;
    return s;
}

std::string summary(const Totals& t, const std::string& commit) {
    return std::to_string(t.runs) + " runs of " + std::to_string(t.runsPerScene.size()) + " scenes, " +
           std::to_string(t.taps) + " taps in all, " + std::to_string(std::lround(t.cpuSeconds)) +
           " CPU seconds; model version " + modelList(t) + "; made by tapsim at commit " + commit + ".";
}

json dataCite(const Totals& t, const std::string& commit, const std::string& date, std::uintmax_t bytes,
              std::size_t files) {
    return {
        {"types", {{"resourceTypeGeneral", "Dataset"}, {"resourceType", "Simulation output"}}},
        {"titles", json::array({{{"title", kTitle}}})},
        {"creators", json::array({{{"name", "The tapsim authors"}, {"nameType", "Organizational"}}})},
        {"publisher", "The tapsim authors"},
        {"publicationYear", date.substr(0, 4)},
        {"dates", json::array({{{"date", date}, {"dateType", "Created"}}})},
        {"version", commit},
        {"language", "en"},
        {"subjects", json::array({{{"subject", "granular compaction"}},
                                  {{"subject", "event-driven molecular dynamics"}},
                                  {{"subject", "hard disks"}},
                                  {{"subject", "Mittag-Leffler relaxation"}}})},
        {"rightsList", json::array({{{"rights", "MIT License"}, {"rightsIdentifier", "MIT"},
                                     {"rightsIdentifierScheme", "SPDX"}}})},
        {"sizes", json::array({std::to_string(files) + " files", std::to_string(bytes) + " bytes"})},
        {"formats", json::array({"application/x-xz (SQLite 3 database, format tapsim-archive/1)",
                                 "application/json"})},
        {"descriptions",
         json::array({{{"descriptionType", "Abstract"},
                       {"description",
                        "Per-tap observables (packing fraction, mobility, coordination and connectivity numbers, "
                        "Delaunay free-volume statistics, arches), pore histograms and positions at the taps the "
                        "figures draw, for every run behind Figures 1-11 of the reproduction. " +
                            summary(t, commit)}},
                      {{"descriptionType", "Methods"},
                       {"description",
                        "Each run is a deterministic function of its scene file (scenes/, with its seed) and "
                        "run index under the stated model version; `make verify` re-simulates archived runs and "
                        "checks them bit for bit. Run files are named by the SHA-256 of what determines them."}},
                      {{"descriptionType", "TechnicalInfo"},
                       {"description", "Schema: data/archive/README.md of the tapsim repository. Checksums: "
                                       "SHA256SUMS (sha256sum -c)."}}})},
        {"relatedIdentifiers", json::array({{{"relatedIdentifier", kStudy.doi},
                                             {"relatedIdentifierType", "DOI"},
                                             {"relationType", "IsSupplementTo"}}})},
        // (DataCite 4.4: the same study with its volume and article number)
        {"relatedItems", json::array({{{"relatedItemType", "JournalArticle"},
                                       {"relationType", "IsSupplementTo"},
                                       {"relatedItemIdentifier", {{"relatedItemIdentifier", kStudy.doi},
                                                                  {"relatedItemIdentifierType", "DOI"}}},
                                       {"titles", json::array({{{"title", kStudy.title}}})},
                                       {"publicationYear", kStudy.year},
                                       {"volume", kStudy.volume},
                                       {"number", kStudy.article},
                                       {"numberType", "Article"},
                                       {"publisher", {{"name", kStudy.journal}}}}})},
    };
}

json roCrate(const std::vector<EntrySummary>& entries, const Totals& t, const std::string& commit,
             const std::string& date, const std::filesystem::path& dir) {
    json graph = json::array();
    json parts = json::array(), scenes = json::array(), results = json::array();
    for (const auto& [scene, runs] : t.runsPerScene) {
        const std::string id = "scenes/" + scene + ".json";
        if (!std::filesystem::exists(dir / id))
            throw InputError((dir / id).string() + ": missing (the archive holds the scene of every run)");
        scenes.push_back({{"@id", id}});
        parts.push_back({{"@id", id}});
        graph.push_back({{"@id", id},
                         {"@type", "File"},
                         {"name", "scene " + scene},
                         {"description", "Scene file as planned (grains, box, intensity protocol, seed, taps, "
                                         "analysis settings); input of the " + std::to_string(runs) +
                                             (runs == 1 ? " run" : " runs") + " made from it"},
                         {"encodingFormat", "application/json"}});
    }
    for (const auto& e : entries) {
        const std::string id = "runs/" + e.name;
        const std::string bytes = readWholeFile(e.compressedPath);
        parts.push_back({{"@id", id}});
        results.push_back({{"@id", id}});
        graph.push_back({{"@id", id},
                         {"@type", "File"},
                         {"name", e.sceneName + " run " + std::to_string(e.runIndex)},
                         {"description", "taps 0.." + std::to_string(e.lastTap) + ", run seed " +
                                             std::to_string(e.seed) + " (scene seed " + std::to_string(e.sceneSeed) +
                                             ", run index " + std::to_string(e.runIndex) + "), model " +
                                             e.modelVersion + ", results digest " + e.resultsDigest},
                         {"encodingFormat", "application/x-xz"},
                         {"contentSize", std::to_string(bytes.size())},
                         {"sha256", sha256Hex(bytes)},
                         {"isBasedOn", {{"@id", "scenes/" + e.sceneName + ".json"}}}});
    }
    graph.push_back({{"@id", "ro-crate-metadata.json"},
                     {"@type", "CreativeWork"},
                     {"conformsTo", {{"@id", "https://w3id.org/ro/crate/1.1"}}},
                     {"about", {{"@id", "./"}}}});
    graph.push_back({{"@id", "./"},
                     {"@type", "Dataset"},
                     {"name", kTitle},
                     {"description", summary(t, commit)},
                     {"datePublished", date},
                     {"license", {{"@id", "https://spdx.org/licenses/MIT"}}},
                     {"citation", {{"@id", kStudyUrl}}},
                     {"hasPart", parts},
                     {"mentions", {{"@id", "#reproduction"}}}});
    graph.push_back({{"@id", "https://spdx.org/licenses/MIT"}, {"@type", "CreativeWork"}, {"name", "MIT License"}});
    graph.push_back({{"@id", kStudyUrl},
                     {"@type", "ScholarlyArticle"},
                     {"name", kStudy.title},
                     {"identifier", kStudyUrl},
                     {"datePublished", kStudy.year},
                     {"pagination", kStudy.article},
                     {"isPartOf", {{"@id", "#study-volume"}}}});
    graph.push_back({{"@id", "#study-volume"},
                     {"@type", "PublicationVolume"},
                     {"volumeNumber", kStudy.volume},
                     {"isPartOf", {{"@id", "#study-journal"}}}});
    graph.push_back({{"@id", "#study-journal"}, {"@type", "Periodical"}, {"name", kStudy.journal}});
    graph.push_back({{"@id", "#tapsim"},
                     {"@type", "SoftwareApplication"},
                     {"name", "tapsim"},
                     {"version", commit},
                     {"description", std::string("event-driven simulation of tapped frictional inelastic disks; model "
                                                 "version ") + modelList(t) + ", analysis version " +
                                         kAnalysisVersion}});
    graph.push_back({{"@id", "#cpu-time"},
                     {"@type", "PropertyValue"},
                     {"name", "CPU time of the runs"},
                     {"value", std::lround(t.cpuSeconds)},
                     {"unitText", "s"}});
    graph.push_back({{"@id", "#reproduction"},
                     {"@type", "CreateAction"},
                     {"name", "Simulation and analysis of every run (settle, tap, analyse, archive pack)"},
                     {"instrument", {{"@id", "#tapsim"}}},
                     {"object", scenes},
                     {"result", results},
                     {"resultComment", summary(t, commit)},
                     {"additionalProperty", {{"@id", "#cpu-time"}}}});
    return {{"@context", "https://w3id.org/ro/crate/1.1/context"}, {"@graph", graph}};
}

}  // namespace

void checkDatasetOptions(const std::string& commit, const std::string& date) {
    const auto digits = [&](std::size_t from, std::size_t n) {
        for (std::size_t k = from; k < from + n; ++k)
            if (!std::isdigit(static_cast<unsigned char>(date[k]))) return -1;
        return std::stoi(date.substr(from, n));
    };
    const bool shaped = date.size() == 10 && date[4] == '-' && date[7] == '-';
    const int year = shaped ? digits(0, 4) : -1, month = shaped ? digits(5, 2) : -1, day = shaped ? digits(8, 2) : -1;
    const bool leap = year % 4 == 0 && (year % 100 != 0 || year % 400 == 0);
    const int days[] = {31, leap ? 29 : 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    // (the dataset's publication date: a year before 1970 is a slip, "0000" no year at all)
    if (year < 1970 || month < 1 || month > 12 || day < 1 || day > days[month - 1])
        throw InputError("option --date: expected a date YYYY-MM-DD, got \"" + date + "\" (years from 1970 on)");
    if (commit.empty() || commit.find_first_of(" \t\n\"") != std::string::npos)
        throw InputError("option --commit: expected a commit id (git describe), got \"" + commit + "\"");
}

void writeDatasetMetadata(const std::string& outDir, const std::string& commit, const std::string& date,
                          const std::vector<EntrySummary>& entries) {
    checkDatasetOptions(commit, date);
    for (const auto& e : entries) {
        if (!std::filesystem::is_regular_file(e.compressedPath))
            throw InputError(e.compressedPath + ": no such compressed entry (option --entries names its folder)");
        // (the .xz stream header; `archive check` decompresses every entry)
        char magic[6] = {};
        std::ifstream(e.compressedPath, std::ios::binary).read(magic, sizeof magic);
        if (std::string(magic, sizeof magic) != std::string("\xFD" "7zXZ\0", 6))
            throw InputError(e.compressedPath + ": not an xz file (it lacks the xz header); `make archive` "
                                                "compresses the entries");
    }
    const std::filesystem::path dir(outDir);
    const Totals t = totalsOf(entries);
    std::uintmax_t bytes = 0;
    for (const auto& e : entries) bytes += std::filesystem::file_size(e.compressedPath);
    writeFilesAtomically({{(dir / "ro-crate-metadata.json").string(), roCrate(entries, t, commit, date, dir).dump(2) + "\n"},
                          {(dir / "datacite.json").string(), dataCite(t, commit, date, bytes, entries.size()).dump(2) + "\n"}});
}

}  // namespace tapsim
