// archive: the compact, citable form of analysed runs (data/archive).
#include <algorithm>
#include <cmath>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "AnalysisSettings.h"
#include "AnalysisStore.h"
#include "AtomicFile.h"
#include "Cli.h"
#include "Errors.h"
#include "FitJson.h"
#include "JsonReader.h"
#include "RunFile.h"
#include "SceneFile.h"
#include "Sha256.h"
#include "Sqlite.h"

#include "Checksums.h"
#include "Metadata.h"
#include "ModelVersion.h"
#include "RunName.h"

namespace {
const char* kAbout = R"(An archive entry (format tapsim-archive/1, data/archive/README.md) is an
analysed run reduced to what the figures and a reader of the dataset need:
the per-tap observables of every tap (table columns listed in the README),
pore histograms only at the taps in --histogram-taps, positions and arch
members only at the taps in --position-taps; the full run's results digest
and analysis digest are recorded in run key "archive". The entry is itself
an SQLite file with the run file's table and column names, so the pipeline's
tools (collect, archtrack, report) read it like a run file.

`archive SUBCOMMAND --help` explains each subcommand.
)";

const char* kPack = R"(Writes ENTRY.db (whole, then renamed) from a complete RUN.db and its analysis
(the analysis file --analysis, made by analyse --out for this run; without
it, the analysis tables in RUN.db), which must match SCENE.json (the planned
scene). The pipeline's figures read such entries, made from the local runs or
unpacked from the archive, so they are drawn from what the archive keeps.
)";
const char* kScene = R"(Writes the scene an entry was simulated and analysed with, to re-simulate it
(settle --run INDEX, tap --until, analyse); its "runs" is the entry's run
index + 1 (the entry does not record how many runs its scene has, and that
does not change a run).
)";
const char* kCompare = R"(Compares a re-simulated, analysed RUN.db (it may stop early: tap --until)
with ENTRY.db, bit for bit, at every archived row up to RUN.db's last tap; a
run of full length is also compared by its results and analysis digests.
Prints one line: the tables compared and, if values differ, the tables where.
)";
const char* kMetadata = "Writes DIR/datacite.json and DIR/ro-crate-metadata.json for the entries\n"
                        "(compressed copies in --entries DIR, named ENTRY.db.xz, each an xz file).\n";
const char* kCheck = R"(Checks an archive folder without re-simulating it (make verify): SHA256SUMS
lists every file but itself, each with its SHA-256; the RO-Crate's SHA-256
and size of each entry; every run of every scene in DIR/scenes is an entry,
every entry is one of them, and each entry's content (model version, scene,
run index, analysis settings) hashes to its name and holds every tap of its
scene, in its taps table and in each analysis table (those of the taps the
figures draw: every one of them). Prints one line per check and one per
problem found.
)";

const char* kFits = R"(Compares the cached fits of an archive (DIR/fits/<key>.json, .curve.tsv) with
the fits the figure rules made again from its entries into the fit cache
CACHE, without --cache-from (make verify): each cached fit must have been made
again (its key: the fit's code, options and input bytes) with its convergence,
chi2, every parameter's value, error and bootstrap error and its curve the
same to a relative 1e-9. Prints one line per problem and one summary line.
)";

const char* kExit = R"(Exit status: 0 done (compare: identical; check: no problem); 1 compare found
a difference, check a problem; 2 bad input (the message names the file, key
or option).
)";

constexpr const char* kArchiveFormat = "tapsim-archive/1";

// Which rows of a table an entry keeps.
enum class Rows { All, HistogramTaps, PositionTaps };

// The archived tables and columns: the one definition of the dataset's
// schema (data/archive/README.md). "*" keeps every column; `ifPresent` are
// kept where the run has them (the stopping paths of model-3 run files).
// Tables a run does not have (observables its scene does not ask for) are
// skipped.
struct Archived {
    const char* table;
    const char* columns;
    Rows rows;
    const char* ifPresent = "";
};
const Archived kArchived[] = {
    {"taps", "tap, xi, events, zeno_slowdowns, detachments, stopped_outright, max_overlap", Rows::All,
     "stopped_by_energy, net_slowdowns, net_stopped, detached_disks, slowed_disks, net_slowed_disks, "
     "study_run_collisions, net_run_collisions"},
    {"timings", "*", Rows::All},
    {"analysis_settings", "*", Rows::All},
    {"analysis_rho", "tap, rho, disks_in_window, packing_height", Rows::All},
    {"analysis_mobility", "*", Rows::All},
    {"analysis_contacts", "tap, cutoff, bulk_disks, mean_coordination, n0, n1, n2, n3, n4, n5, n6", Rows::All},
    {"analysis_pores", "tap, bulk_triangles, tail_count", Rows::All},
    {"analysis_pore_histogram", "*", Rows::HistogramTaps},
    {"analysis_arches", "*", Rows::All},
    {"analysis_arch_members", "*", Rows::PositionTaps},
    {"analysis_order", "*", Rows::All},
    {"snapshots", "*", Rows::PositionTaps},
    {"bodies", "*", Rows::All},  // a mixture's (run format 2)
    {"frames", "*", Rows::All},  // a scene's frames of one tap (key "frames")
};

// A tap list (of taps -1 .. lastTap) as an SQL condition on column `tap`
// (only integers go in).
std::string tapCondition(const std::string& list, const std::string& where, long lastTap) {
    if (list.empty()) return "0";
    std::string sql;
    for (const auto& item : tapsim::splitList(list, where)) {
        std::vector<long> v;
        std::stringstream parts(item);
        for (std::string p; std::getline(parts, p, ':');) {
            long x = 0;
            const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), x);
            if (ec != std::errc() || end != p.data() + p.size() || p.empty() || x < -1)
                throw tapsim::InputError(where + ": expected taps T, A:B or A:B:S (integers >= -1), got \"" +
                                         item + "\"");
            v.push_back(x);
        }
        if (v.size() > 3 || (v.size() == 3 && v[2] < 1) || (v.size() >= 2 && v[1] < v[0]))
            throw tapsim::InputError(where + ": expected taps T, A:B or A:B:S with A <= B and S >= 1, got \"" +
                                     item + "\"");
        if (v.front() > lastTap || v[v.size() > 1 ? 1 : 0] > lastTap)
            throw tapsim::InputError(where + ": \"" + item + "\" names taps the run does not hold (its taps: -1 to " +
                                     std::to_string(lastTap) + ")");
        const std::string a = std::to_string(v[0]);
        std::string c = v.size() == 1 ? "tap = " + a : "tap BETWEEN " + a + " AND " + std::to_string(v[1]);
        if (v.size() == 3) c += " AND (tap - " + a + ") % " + std::to_string(v[2]) + " = 0";
        sql += (sql.empty() ? "(" : " OR (") + c + ")";
    }
    return sql;
}

struct Column {
    std::string name, type;
    bool notNull = false;
    int pk = 0;  // position in the primary key, 0 if not in it
};

std::vector<Column> tableColumns(tapsim::Database& db, const std::string& schema, const std::string& table) {
    std::vector<Column> cols;
    tapsim::Statement s(db, "PRAGMA " + schema + ".table_info(" + table + ")");
    while (s.step()) cols.push_back({s.text(1), s.text(2), s.integer(3) != 0, static_cast<int>(s.integer(5))});
    return cols;
}

bool hasTable(tapsim::Database& db, const std::string& schema, const std::string& table) {
    tapsim::Statement s(db, "SELECT 1 FROM " + schema + ".sqlite_master WHERE type = 'table' AND name = ?");
    s.bind(1, table);
    return s.step();
}

// The first tap of `condition` (tapCondition's, on taps -1 .. lastTap) at
// which `table` of `db` holds no row, if any (a table it lacks holds none).
std::optional<long> firstTapWithout(tapsim::Database& db, const std::string& table, const std::string& condition,
                                    long lastTap) {
    const std::string held = hasTable(db, "main", table) ? " AND tap NOT IN (SELECT tap FROM main." + table + ")" : "";
    tapsim::Statement s(db, "WITH RECURSIVE t(tap) AS (SELECT -1 UNION ALL SELECT tap + 1 FROM t WHERE tap < " +
                                std::to_string(lastTap) + ") SELECT tap FROM t WHERE (" + condition + ")" + held +
                                " ORDER BY tap LIMIT 1");
    if (!s.step()) return std::nullopt;
    return s.integer(0);
}

// The archived columns of a table as they are in `schema`.
std::vector<Column> archivedColumns(tapsim::Database& db, const std::string& schema, const Archived& a) {
    const auto all = tableColumns(db, schema, a.table);
    if (std::string(a.columns) == "*") return all;
    std::vector<Column> cols;
    std::stringstream in(a.columns);
    for (std::string name; std::getline(in, name, ',');) {
        name.erase(0, name.find_first_not_of(' '));
        auto it = std::find_if(all.begin(), all.end(), [&](const Column& c) { return c.name == name; });
        if (it == all.end())
            throw tapsim::InputError(db.path() + ": table " + a.table + " has no column " + name +
                                     " (a run file of an older format?)");
        cols.push_back(*it);
    }
    std::stringstream optional(a.ifPresent);
    for (std::string name; std::getline(optional, name, ',');) {
        name.erase(0, name.find_first_not_of(' '));
        auto it = std::find_if(all.begin(), all.end(), [&](const Column& c) { return c.name == name; });
        if (it != all.end()) cols.push_back(*it);
    }
    return cols;
}

std::string columnList(const std::vector<Column>& cols) {
    std::string s;
    for (const auto& c : cols) s += (s.empty() ? "" : ", ") + c.name;
    return s;
}

// Primary-key columns among `cols`, in key order.
std::string keyList(const std::vector<Column>& cols) {
    std::vector<const Column*> key;
    for (const auto& c : cols)
        if (c.pk > 0) key.push_back(&c);
    std::sort(key.begin(), key.end(), [](const Column* a, const Column* b) { return a->pk < b->pk; });
    std::string s;
    for (const auto* c : key) s += (s.empty() ? "" : ", ") + c->name;
    return s;
}

std::string createStatement(const std::string& table, const std::vector<Column>& cols) {
    std::string sql = "CREATE TABLE main." + table + " (";
    for (const auto& c : cols) sql += c.name + " " + c.type + (c.notNull ? " NOT NULL" : "") + ", ";
    const std::string key = keyList(cols);
    const bool rowid = key.find(',') == std::string::npos &&
                       std::find_if(cols.begin(), cols.end(), [&](const Column& c) {
                           return c.name == key && c.type == "INTEGER";
                       }) != cols.end();
    return sql + "PRIMARY KEY (" + key + "))" + (rowid ? "" : " WITHOUT ROWID");
}

// The SELECT of the archived rows of `a` from `schema`, in key order.
std::string selectRows(const Archived& a, const std::vector<Column>& cols, const std::string& schema,
                       const std::string& histogramTaps, const std::string& positionTaps, const std::string& extra) {
    std::string where = a.rows == Rows::HistogramTaps ? histogramTaps
                        : a.rows == Rows::PositionTaps ? positionTaps
                                                       : "1";
    if (!extra.empty()) where = "(" + where + ") AND " + extra;
    return "SELECT " + columnList(cols) + " FROM " + schema + "." + a.table + " WHERE " + where + " ORDER BY " +
           keyList(cols);
}

bool hasTapColumn(const std::vector<Column>& cols) {
    return std::any_of(cols.begin(), cols.end(), [](const Column& c) { return c.name == "tap"; });
}

bool isAnalysisTable(const std::string& table) { return table.rfind("analysis_", 0) == 0; }

// Where a run's analysis tables are: its analysis file (option --analysis,
// refused if it names another run), or the run file itself.
std::string analysisOf(const std::string& runPath, const std::string& analysisOption,
                       const std::string& resultsDigest) {
    if (analysisOption.empty()) return runPath;
    if (tapsim::analysedResultsDigest(analysisOption) != resultsDigest)
        throw tapsim::InputError("option --analysis: " + analysisOption + " is the analysis of another run than " +
                                 runPath + " (its analysed_run.results_digest differs); analyse this run again "
                                 "(make analyses)");
    return analysisOption;
}

// Analysis tables are archived only for the observables the scene asks for
// (a run file may hold tables of an earlier analysis).
bool asked(const std::string& table, const std::vector<std::string>& observables) {
    if (!isAnalysisTable(table) || table == "analysis_settings") return true;
    for (const auto& o : observables) {
        const auto tables = tapsim::analysisTablesOf(o);
        if (std::find(tables.begin(), tables.end(), table) != tables.end()) return true;
    }
    return false;
}

std::string observableCondition(const std::vector<std::string>& observables) {
    std::string sql = "observable IN (";
    for (std::size_t k = 0; k < observables.size(); ++k) sql += (k ? ", '" : "'") + observables[k] + "'";
    return sql + ")";
}

double totalCpuSeconds(tapsim::Database& db, const std::string& schema) {
    tapsim::Statement s(db, "SELECT total(cpu_seconds) FROM " + schema + ".timings");
    s.step();
    return s.number(0);
}

int pack(const std::string& runPath, const std::string& analysisOption, const std::string& scenePath,
         const std::string& out, const std::string& histogramList, const std::string& positionList) {
    const tapsim::RunFile run(runPath);
    if (!run.archiveRecord().empty()) throw tapsim::InputError(runPath + ": is an archive entry already");
    const std::string histogramTaps = tapCondition(histogramList, "option --histogram-taps", run.lastTap());
    const std::string positionTaps = tapCondition(positionList, "option --position-taps", run.lastTap());
    const tapsim::SceneFile scene = tapsim::readScene(scenePath);
    if (tapsim::canonicalSimulation(scene) != tapsim::canonicalSimulation(run.scene()) ||
        scene.model != run.scene().model)
        throw tapsim::InputError("option --scene: " + scenePath + " is not the scene of " + runPath);
    if (run.lastTap() != scene.taps)
        throw tapsim::InputError(runPath + ": holds taps up to " + std::to_string(run.lastTap()) + " of " +
                                 std::to_string(scene.taps) + "; finish it with `tap` first");
    const auto settings = tapsim::readAnalysisSettings(scene.analysis, scenePath);
    const std::string resultsDigest = run.resultsDigest();
    const std::string analysisPath = analysisOf(runPath, analysisOption, resultsDigest);
    {
        tapsim::Database db(analysisPath, tapsim::Database::Mode::ReadOnly);
        for (const auto& o : settings.observables) {
            const bool has = hasTable(db, "main", "analysis_settings");
            std::optional<tapsim::Statement> s;
            if (has) {
                s.emplace(db, "SELECT settings FROM analysis_settings WHERE observable = ?");
                s->bind(1, o);
            }
            if (!has || !s->step() || s->text(0) != settings.settingsOf(o))
                throw tapsim::InputError(analysisPath + ": observable " + o + " is not analysed with the settings of " +
                                         scenePath + "; run `analyse` (make analyses) first");
        }
        // The record names only taps the entry holds: histograms the analysis
        // has (of pores the scene asks for), positions the run keeps.
        const bool pores = asked("analysis_pore_histogram", settings.observables);
        if (const auto t = firstTapWithout(db, pores ? "analysis_pore_histogram" : "", histogramTaps, run.lastTap()))
            throw tapsim::InputError("option --histogram-taps: tap " + std::to_string(*t) + ": " + analysisPath +
                                     " holds no pore histogram there" + (pores ? "" : " (its scene does not ask for pores)"));
        tapsim::Database runDb(runPath, tapsim::Database::Mode::ReadOnly);
        if (const auto t = firstTapWithout(runDb, "snapshots", positionTaps, run.lastTap()))
            throw tapsim::InputError("option --position-taps: tap " + std::to_string(*t) + ": the run keeps no positions "
                                     "there (" + runPath + ": its scene's keep_positions)");
    }

    nlohmann::json record = {{"format", kArchiveFormat},
                             {"scene_name", std::filesystem::path(scenePath).stem().string()},
                             {"source", std::filesystem::path(runPath).filename().string()},
                             {"last_tap", run.lastTap()},
                             {"results_digest", resultsDigest},
                             {"analysis_digest", tapsim::analysisDigest(analysisPath, settings.observables)},
                             {"analysis", scene.analysis},
                             {"histogram_taps", histogramList},
                             {"position_taps", positionList}};

    tapsim::writeThroughTemporary(out, [&](const std::string& tmp) {
        tapsim::Database db(tmp, tapsim::Database::Mode::Create);
        tapsim::Statement attach(db, "ATTACH DATABASE ? AS src");
        attach.bind(1, runPath);
        attach.step();
        // the analysis tables' schema: the run's own, or the analysis file's
        const std::string ana = analysisOption.empty() ? "src" : "ana";
        if (!analysisOption.empty()) {
            tapsim::Statement attachAnalysis(db, "ATTACH DATABASE ? AS ana");
            attachAnalysis.bind(1, analysisPath);
            attachAnalysis.step();
        }
        record["cpu_seconds"] = totalCpuSeconds(db, "src");
        db.exec("BEGIN");
        db.exec("CREATE TABLE main.run (key TEXT PRIMARY KEY, value TEXT NOT NULL) WITHOUT ROWID");
        db.exec("INSERT INTO main.run SELECT key, value FROM src.run ORDER BY key");
        tapsim::Statement r(db, "INSERT INTO main.run VALUES ('archive', ?)");
        r.bind(1, tapsim::canonicalJson(record));
        r.step();
        for (const auto& a : kArchived) {
            const std::string from = isAnalysisTable(a.table) ? ana : "src";
            if (!hasTable(db, from, a.table) || !asked(a.table, settings.observables)) continue;
            const auto cols = archivedColumns(db, from, a);
            db.exec(createStatement(a.table, cols));
            const bool settingsTable = std::string(a.table) == "analysis_settings";
            db.exec("INSERT INTO main." + std::string(a.table) + " " +
                    selectRows(a, cols, from, histogramTaps, positionTaps,
                               settingsTable ? observableCondition(settings.observables) : ""));
        }
        db.exec("COMMIT");
        db.exec("DETACH DATABASE src");
        if (!analysisOption.empty()) db.exec("DETACH DATABASE ana");
    });
    return 0;
}

// What is wrong with the analysis tables of an entry (empty if nothing):
// every table of the observables its record asks for is there, the per-tap
// tables hold every analysed tap 0..lastTap (analysis_mobility, whose mu(t)
// pairs t with t + 1, up to lastTap - 1) and the pore histograms every tap of
// histogram_taps, each tap with as many rows as the others (a row per
// cut-off, bin or region), no table a row at a tap it does not keep, and the
// arch members of each tap the disks_in_arches of analysis_arches.
std::string analysisGap(tapsim::Database& db, const nlohmann::json& record, long lastTap) {
    const auto observables = tapsim::readAnalysisSettings(record.at("analysis"), "its record").observables;
    const std::string histogramTaps = tapCondition(record.at("histogram_taps"), "histogram_taps", lastTap);
    const std::string positionTaps = tapCondition(record.at("position_taps"), "position_taps", lastTap);
    for (const auto& a : kArchived) {
        const std::string table = a.table;
        if (!isAnalysisTable(table) || table == "analysis_settings" || !asked(table, observables)) continue;
        if (!hasTable(db, "main", table)) return "lacks table " + table + " of the observables it was analysed for";
        const long last = table == "analysis_mobility" ? lastTap - 1 : lastTap;
        const std::string kept = "tap >= 0 AND tap <= " + std::to_string(last) + " AND (" +
                                 (a.rows == Rows::All ? "1" : a.rows == Rows::HistogramTaps ? histogramTaps : positionTaps) + ")";
        tapsim::Statement outside(db, "SELECT tap FROM " + table + " WHERE NOT (" + kept + ") LIMIT 1");
        if (outside.step())
            return "its table " + table + " holds a row at tap " + std::to_string(outside.integer(0)) +
                   ", which the entry does not keep";
        if (a.rows == Rows::PositionTaps) {
            tapsim::Statement members(db, "SELECT a.tap FROM analysis_arches a WHERE (" + positionTaps +
                                              ") AND a.disks_in_arches <> (SELECT count(*) FROM analysis_arch_members m "
                                              "WHERE m.tap = a.tap) LIMIT 1");
            if (members.step())
                return "its table analysis_arch_members does not hold the disks_in_arches of analysis_arches at tap " +
                       std::to_string(members.integer(0));
            continue;
        }
        if (const auto t = firstTapWithout(db, table, kept, last))
            return "its table " + table + " holds no row at tap " + std::to_string(*t) + " (it keeps " +
                   (a.rows == Rows::All ? "every analysed tap 0.." + std::to_string(last) : "the taps of histogram_taps") +
                   ")";
        tapsim::Statement perTap(db, "SELECT min(n), max(n) FROM (SELECT count(*) AS n FROM " + table + " GROUP BY tap)");
        if (perTap.step() && perTap.integer(0) != perTap.integer(1))
            return "its table " + table + " holds " + std::to_string(perTap.integer(0)) + " rows at one tap and " +
                   std::to_string(perTap.integer(1)) + " at another";
    }
    return "";
}

// The record of an archive entry (as `pack` writes it), every key checked.
nlohmann::json recordOf(const std::string& entryPath) {
    const tapsim::RunFile entry(entryPath);
    if (entry.archiveRecord().empty())
        throw tapsim::InputError(entryPath + ": is a run file, not an archive entry (run key \"archive\" missing)");
    const std::string where = entryPath + ": run key \"archive\"";
    const auto record = tapsim::parseJson(entry.archiveRecord(), where);
    const auto refuse = [&](const std::string& key, const char* expected) {
        throw tapsim::InputError(where + ": key " + key + ": expected " + expected +
                                 ": the entry is damaged; restore it from the archive (git checkout)");
    };
    if (!record.is_object()) refuse("(the record)", "an object");
    for (const char* key : {"scene_name", "source", "results_digest", "analysis_digest", "histogram_taps", "position_taps"})
        if (!record.contains(key) || !record[key].is_string()) refuse(key, "a text");
    if (!record.contains("last_tap") || !record["last_tap"].is_number_integer() ||
        record["last_tap"].get<long long>() < 0 || record["last_tap"].get<long long>() > (1 << 30))
        refuse("last_tap", "the last tap (an integer, 0 or more)");
    if (!record.contains("cpu_seconds") || !record["cpu_seconds"].is_number()) refuse("cpu_seconds", "a number");
    if (!record.contains("analysis") || !record["analysis"].is_object()) refuse("analysis", "the analysis settings (an object)");
    return record;
}

int scene(const std::string& entryPath, const std::string& out) {
    const auto record = recordOf(entryPath);
    const tapsim::RunFile entry(entryPath);
    nlohmann::json s = entry.scene().simulation;
    s["analysis"] = record.at("analysis");
    s["model"] = entry.scene().model;
    // The number of runs does not determine a run, and the entry does not
    // record it; the run re-simulated must be one of them.
    s["runs"] = entry.runIndex() + 1;
    tapsim::writeFileAtomically(out, s.dump(2) + "\n");
    return 0;
}

// SHA-256 of the archived rows of each table (timings excepted: they are
// not results) with tap <= lastTap, by table, the first the run table
// without the record. The analysis tables are read from `analysisSchema` (a
// run's analysis file, or the run itself), the others from `schema`; the
// tables are those `reference` holds.
std::vector<std::pair<std::string, std::string>> rowsDigests(tapsim::Database& db, const std::string& schema,
                                                             const std::string& analysisSchema,
                                                             const std::string& reference, const nlohmann::json& record,
                                                             int lastTap) {
    // (the entry's own lists, checked against its run when it was packed)
    const long entryLastTap = record.at("last_tap");
    const std::string histogramTaps = tapCondition(record.at("histogram_taps"), "histogram_taps", entryLastTap);
    const std::string positionTaps = tapCondition(record.at("position_taps"), "position_taps", entryLastTap);
    std::vector<std::pair<std::string, std::string>> digests;
    const auto digest = [&](const std::string& table, const std::string& sql) {
        tapsim::Sha256 h;
        tapsim::Statement s(db, sql);
        tapsim::hashRows(h, s.get());
        digests.emplace_back(table, h.hexDigest());
    };
    digest("run", "SELECT key, value FROM " + schema + ".run WHERE key <> 'archive' ORDER BY key");
    for (const auto& a : kArchived) {
        if (std::string(a.table) == "timings" || !hasTable(db, reference, a.table)) continue;
        const auto cols = archivedColumns(db, reference, a);
        const bool analysisTable = isAnalysisTable(a.table);
        // Up to the run's last tap, and for tables that end before it (mobility
        // at t needs t + 1) up to the last row the run has.
        const std::string upTo = hasTapColumn(cols) ? "tap <= " + std::to_string(lastTap) + " AND tap <= (SELECT max(tap) FROM " +
                                                          (analysisTable ? "ana." : "run.") + a.table + ")"
                                                    : "";
        digest(a.table, selectRows(a, cols, analysisTable ? analysisSchema : schema, histogramTaps, positionTaps, upTo));
    }
    return digests;
}

int compare(const std::string& entryPath, const std::string& runPath, const std::string& analysisOption) {
    const auto record = recordOf(entryPath);
    const tapsim::RunFile run(runPath);
    if (!run.archiveRecord().empty()) throw tapsim::InputError(runPath + ": is an archive entry, not a run");
    const int lastTap = run.lastTap();
    if (lastTap > record.at("last_tap").get<int>())
        throw tapsim::InputError(runPath + ": has more taps than " + entryPath);

    tapsim::Database db(entryPath, tapsim::Database::Mode::ReadOnly);
    tapsim::Statement attach(db, "ATTACH DATABASE ? AS run");
    attach.bind(1, runPath);
    attach.step();
    // the run's analysis: its analysis file, or its own tables
    const std::string analysisPath = analysisOf(runPath, analysisOption, run.resultsDigest());
    tapsim::Statement attachAnalysis(db, "ATTACH DATABASE ? AS ana");
    attachAnalysis.bind(1, analysisPath);
    attachAnalysis.step();
    for (const auto& a : kArchived) {
        const bool analysisTable = isAnalysisTable(a.table);
        if (hasTable(db, "main", a.table) && !hasTable(db, analysisTable ? "ana" : "run", a.table))
            throw tapsim::InputError((analysisTable ? analysisPath : runPath) + ": has no table " + a.table +
                                     " (analyse the run with the entry's scene)");
    }
    const auto archived = rowsDigests(db, "main", "main", "main", record, lastTap),
               rerun = rowsDigests(db, "run", "ana", "main", record, lastTap);
    std::string tables, differ;
    const auto add = [](std::string& list, const std::string& table) { list += (list.empty() ? "" : ", ") + table; };
    for (std::size_t k = 0; k < archived.size(); ++k) {
        if (archived[k].first != "run") add(tables, archived[k].first);  // (the run table: the run's keys)
        if (archived[k].second != rerun[k].second) add(differ, archived[k].first);
    }
    std::cout << entryPath << " vs " << runPath << " (taps -1.." << lastTap << "; " << tables << "): "
              << (differ.empty() ? "every archived value identical" : "archived values DIFFER (in " + differ + ")");
    bool equal = differ.empty();
    if (lastTap == record.at("last_tap").get<int>()) {
        const bool results = run.resultsDigest() == record.at("results_digest").get<std::string>();
        const auto observables = tapsim::readAnalysisSettings(record.at("analysis"), entryPath).observables;
        const bool analysis =
            tapsim::analysisDigest(analysisPath, observables) == record.at("analysis_digest").get<std::string>();
        std::cout << "; results digest " << (results ? "identical" : "DIFFERS") << "; analysis digest "
                  << (analysis ? "identical" : "DIFFERS");
        equal = equal && results && analysis;
    }
    std::cout << "\n";
    return equal ? 0 : 1;
}

// `archive check DIR`: what can be checked of an archive without
// re-simulating it. Each problem found is one line; the result one line per check.
class ArchiveCheck {
public:
    ArchiveCheck(std::filesystem::path dir, std::string model) : dir_(std::move(dir)), model_(std::move(model)) {
        if (!std::filesystem::is_directory(dir_))
            throw tapsim::InputError("archive check: " + dir_.string() + " is not a folder");
        if (!std::filesystem::exists(dir_ / "SHA256SUMS"))
            throw tapsim::InputError("archive check: " + (dir_ / "SHA256SUMS").string() +
                                     ": missing (is it an archive? `make archive` writes one)");
    }

    // SHA256SUMS: every line well formed, every file it lists present with that
    // SHA-256, and no file of the folder unlisted.
    void checksums() {
        const auto listed = tapsim::parseChecksums(
            tapsim::readWholeFile((dir_ / "SHA256SUMS").string()),
            [this](int line, const std::string& what) { problem("SHA256SUMS line " + std::to_string(line) + ": " + what); });
        int matching = 0;
        for (const auto& [file, hash] : listed) {
            const auto path = dir_ / file;
            if (file == "SHA256SUMS" || file.find("..") != std::string::npos || file[0] == '/') {
                problem("SHA256SUMS: lists " + file + ", which is not a file of the archive");
            } else if (!std::filesystem::is_regular_file(path)) {
                problem(file + ": listed in SHA256SUMS, missing");
            } else if (sha256Of(path) != hash) {
                problem(file + ": its SHA-256 is not the one SHA256SUMS lists (changed or damaged)");
            } else {
                ++matching;
            }
        }
        int files = 0;
        for (const auto& e : std::filesystem::recursive_directory_iterator(dir_)) {
            if (!e.is_regular_file()) continue;
            const std::string file = std::filesystem::relative(e.path(), dir_).string();
            if (file == "SHA256SUMS") continue;
            ++files;
            if (!listed.count(file)) problem(file + ": not listed in SHA256SUMS");
        }
        report("SHA256SUMS lists " + std::to_string(listed.size()) + " files, " + std::to_string(matching) +
               " of them present with that SHA-256; the folder holds " + std::to_string(files) + " files besides it");
    }

    // ro-crate-metadata.json: the SHA-256 and size it records of every entry.
    void roCrate() {
        const auto path = dir_ / "ro-crate-metadata.json";
        std::set<std::string> recorded;
        int matching = 0;
        try {
            const auto j = nlohmann::json::parse(tapsim::readWholeFile(path.string()));
            for (const auto& item : j.at("@graph")) {
                const std::string id = item.value("@id", "");
                if (id.rfind("runs/", 0) != 0) continue;
                recorded.insert(id);
                const auto file = dir_ / id;
                if (!std::filesystem::is_regular_file(file)) {
                    problem("ro-crate-metadata.json: records " + id + ", which is missing");
                } else if (item.value("sha256", "") != sha256Of(file) ||
                           item.value("contentSize", "") != std::to_string(std::filesystem::file_size(file))) {
                    problem(id + ": its SHA-256 or size is not the one ro-crate-metadata.json records");
                } else {
                    ++matching;
                }
            }
        } catch (const std::exception& e) {
            problem("ro-crate-metadata.json: cannot be read as an RO-Crate (" + std::string(e.what()) + ")");
        }
        for (const auto& entry : entries())
            if (!recorded.count("runs/" + entry)) problem("runs/" + entry + ": not recorded in ro-crate-metadata.json");
        report("ro-crate-metadata.json records " + std::to_string(recorded.size()) + " entries, " +
               std::to_string(matching) + " of them with the SHA-256 and size of the file");
    }

    // The entries against the scenes: every run of every scene in scenes/ is
    // an entry named by the hash of what determines it, every entry is one of
    // them, and each entry's content (model version, scene, run index,
    // analysis settings) hashes to its name and holds every tap of its scene
    // (taps and analysis tables, analysisGap).
    void entriesAgainstScenes() {
        std::map<std::string, std::pair<std::string, int>> expected;  // entry -> scene, run index
        std::map<std::string, tapsim::SceneFile> scenes;
        if (std::filesystem::is_directory(dir_ / "scenes"))
            for (const auto& e : std::filesystem::directory_iterator(dir_ / "scenes")) {
                if (e.path().extension() != ".json") continue;
                const std::string name = e.path().stem().string();
                try {
                    const tapsim::SceneFile scene = tapsim::readScene(e.path().string(), model_);
                    for (int r = 0; r < scene.runs; ++r) {
                        const std::string run = tapsim::runName(scene, r);
                        expected[run + "." + tapsim::analysisName(run, scene.analysis) + ".db.xz"] = {name, r};
                    }
                    scenes.emplace(name, scene);
                } catch (const tapsim::InputError& err) {
                    problem(std::string("scenes/") + e.path().filename().string() + ": " + err.what());
                }
            }
        int sound = 0;
        const auto present = entries();
        for (const auto& entry : present) {
            const auto it = expected.find(entry);
            if (it == expected.end()) {
                problem("runs/" + entry + ": not a run of the scenes in scenes/ (under model version " + model_ +
                        " where a scene names none)");
                continue;
            }
            const auto& [sceneName, index] = it->second;
            if (entryMatches("runs/" + entry, entry, sceneName, index, scenes.at(sceneName))) ++sound;
        }
        for (const auto& [entry, run] : expected)
            if (!present.count(entry))
                problem("runs/" + entry + ": missing (run " + std::to_string(run.second) + " of scene " + run.first + ")");
        report(std::to_string(present.size()) + " entries for the " + std::to_string(expected.size()) + " runs of the " +
               std::to_string(scenes.size()) + " scenes in scenes/; " + std::to_string(sound) +
               " of them named by the hash of the model version, scene, run index and analysis settings they hold, "
               "with every tap of their scene in every table");
    }

    // fits/: every file the fit result <key>.json of a figure, named by its
    // cache key (which hashes the fit's code, options and input bytes: make
    // verify fits it again from the entries, `archive fits`), or its curve
    // <key>.curve.tsv; each result readable as one (fit/README.md, "Output"),
    // with the input columns its curve is headed by.
    void fits() {
        const auto folder = dir_ / "fits";
        if (!std::filesystem::is_directory(folder)) {
            report("no fits/ (no cached fit; make figures fits every one it draws)");
            return;
        }
        int results = 0, curves = 0;
        for (const auto& e : std::filesystem::directory_iterator(folder)) {
            const std::string file = e.path().filename().string(), id = "fits/" + file;
            const std::string key = file.substr(0, 64);
            const std::string suffix = file.size() > 64 ? file.substr(64) : "";
            if (key.size() != 64 || key.find_first_not_of("0123456789abcdef") != std::string::npos || (suffix != ".json" && suffix != ".curve.tsv")) {
                problem(id + ": not a fit result <key>.json or curve <key>.curve.tsv (key: 64 hex digits)");
                continue;
            }
            const auto result = folder / (key + ".json");
            try {
                const auto j = tapsim::readFitResult(result.string());
                const auto& input = j.at("input");
                const std::string columns = input.at("x").get<std::string>() + "\t" + input.at("y").get<std::string>();
                input.at("file").get<std::string>();
                if (suffix == ".json") {
                    if (j.value("cache_key", "") != key)
                        problem(id + ": its cache_key " + j.value("cache_key", "(none)") + " is not its name");
                    else
                        ++results;
                } else {
                    const std::string text = tapsim::readWholeFile(e.path().string());
                    if (text.substr(0, text.find('\n')) != columns)
                        problem(id + ": its header is not the columns of " + key + ".json (" + columns + ")");
                    else
                        ++curves;
                }
            } catch (const std::exception& err) {
                problem(id + (suffix == ".json" ? ": " : ": the curve of " + result.filename().string() + ", which ") +
                        "is no fit result with its input (file, x, y): " + err.what());
            }
        }
        report("fits/ holds " + std::to_string(results) + " fit results named by their cache keys, " +
               std::to_string(curves) + " of them with their curves (make verify fits them again from the entries)");
    }

    int finish() const {
        for (const auto& line : problems_) std::cout << "archive check: " << dir_.string() << ": PROBLEM " << line << "\n";
        for (const auto& line : reports_) std::cout << "archive check: " << dir_.string() << ": " << line << "\n";
        if (!problems_.empty())
            std::cout << "archive check: " << problems_.size() << " problems; restore the archive (git checkout -- "
                      << dir_.string() << ") or rebuild it (make archive)\n";
        return problems_.empty() ? 0 : 1;
    }

private:
    void problem(const std::string& line) { problems_.push_back(line); }
    void report(const std::string& line) { reports_.push_back(line); }

    static std::string sha256Of(const std::filesystem::path& path) {
        return tapsim::sha256Hex(tapsim::readWholeFile(path.string()));
    }

    std::set<std::string> entries() const {
        std::set<std::string> names;
        if (std::filesystem::is_directory(dir_ / "runs"))
            for (const auto& e : std::filesystem::directory_iterator(dir_ / "runs"))
                if (e.is_regular_file()) names.insert(e.path().filename().string());
        return names;
    }

    bool entryMatches(const std::string& id, const std::string& entry, const std::string& sceneName, int index,
                      const tapsim::Scene& scene) {
        const auto tmp = std::filesystem::temp_directory_path() /
                         ("tapsim-check-" + std::to_string(getpid()) + "-" + entry.substr(0, 20) + ".db");
        struct Remove {
            std::filesystem::path p;
            ~Remove() { std::filesystem::remove(p); }
        } removeTmp{tmp};
        std::string why;
        try {
            decompress(dir_ / id, tmp);
            const tapsim::RunFile run(tmp.string());
            const auto record = recordOf(tmp.string());
            const std::string name = tapsim::runName(run.scene(), run.runIndex());
            tapsim::Database db(tmp.string(), tapsim::Database::Mode::ReadOnly);
            tapsim::Statement taps(db, "SELECT count(*), min(tap), max(tap) FROM taps");
            taps.step();
            if (name + "." + tapsim::analysisName(name, record.at("analysis")) + ".db.xz" != entry)
                why = "its content (model version " + run.modelVersion() + ", run index " +
                      std::to_string(run.runIndex()) + ", its scene and analysis settings) hashes to another name";
            else if (record.at("scene_name") != sceneName || run.runIndex() != index)
                why = "holds run " + std::to_string(run.runIndex()) + " of scene " + record.at("scene_name").dump() +
                      ", expected run " + std::to_string(index) + " of " + sceneName;
            else if (taps.integer(1) != -1 || taps.integer(2) != scene.taps || taps.integer(0) != scene.taps + 2 ||
                     record.at("last_tap") != scene.taps)
                why = "does not hold every tap -1.." + std::to_string(scene.taps) + " of its scene";
            else
                why = analysisGap(db, record, scene.taps);
        } catch (const std::exception& e) {
            why = std::string("cannot be read as an entry: ") + e.what();
        }
        if (!why.empty()) problem(id + ": " + why);
        return why.empty();
    }

    static void decompress(const std::filesystem::path& xz, const std::filesystem::path& out) {
        std::string quoted = "'";
        for (char c : xz.string()) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
        std::FILE* in = popen(("xz -dc -- " + quoted + "' 2>/dev/null").c_str(), "r");
        if (!in) throw std::runtime_error("cannot run xz");
        std::string bytes;
        char buf[1 << 16];
        for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, in)) > 0;) bytes.append(buf, n);
        if (pclose(in) != 0) throw tapsim::InputError("not an xz file (xz -dc fails)");
        tapsim::writeFileAtomically(out.string(), bytes);
    }

    std::filesystem::path dir_;
    std::string model_;  // of the scenes in scenes/ that do not name one
    std::vector<std::string> problems_, reports_;
};

int check(const std::string& dir, const std::string& model) {
    ArchiveCheck c(dir, model);
    c.checksums();
    c.roCrate();
    c.entriesAgainstScenes();
    c.fits();
    return c.finish();
}

// Fits made again agree with the cached ones to this relative difference
// (the same code and input give the same bits; another compiler or libm may
// move the last ones).
constexpr double kFitTolerance = 1e-9;

bool agree(const nlohmann::json& a, const nlohmann::json& b) {
    if (a.is_null() || b.is_null() || !a.is_number() || !b.is_number()) return a == b;
    const double x = a.get<double>(), y = b.get<double>();
    return std::abs(x - y) <= kFitTolerance * std::max(std::abs(x), std::abs(y));
}

// What differs between a cached fit and the same fit made again (empty if
// nothing): convergence, chi2, each parameter's value and errors, the curve.
std::string fitDifference(const std::filesystem::path& cached, const std::filesystem::path& refitted) {
    const auto a = tapsim::readFitResult(cached.string()), b = tapsim::readFitResult(refitted.string());
    const auto shown = [](const nlohmann::json& v) { return v.is_number() ? tapsim::formatNumber(v.get<double>()) : v.dump(); };
    if (a.at("converged") != b.at("converged"))
        return "converged " + a.at("converged").dump() + " cached, " + b.at("converged").dump() + " re-derived";
    for (const char* k : {"chi2", "runs"})
        if (!agree(a.value(k, nlohmann::json()), b.value(k, nlohmann::json())))
            return std::string(k) + " " + shown(a.value(k, nlohmann::json())) + " cached, " +
                   shown(b.value(k, nlohmann::json())) + " re-derived";
    const auto &pa = a.at("parameters"), &pb = b.at("parameters");
    for (const auto& [name, p] : pa.items()) {
        if (!pb.contains(name)) return "parameter " + name + ": not in the fit made again";
        for (const char* k : {"value", "error", "bootstrap_error"})
            if (!agree(p.value(k, nlohmann::json()), pb.at(name).value(k, nlohmann::json())))
                return "parameter " + name + ": " + k + " " + shown(p.value(k, nlohmann::json())) + " cached, " +
                       shown(pb.at(name).value(k, nlohmann::json())) + " re-derived from the archived runs";
    }
    if (pa.size() != pb.size()) return "the fit made again has other parameters";
    auto curveOf = [](const std::filesystem::path& json) {
        auto curve = json;
        curve.replace_extension(".curve.tsv");
        return std::filesystem::exists(curve) ? std::optional(tapsim::readWholeFile(curve.string())) : std::nullopt;
    };
    const auto ca = curveOf(cached), cb = curveOf(refitted);
    if (ca.has_value() != cb.has_value()) return ca ? "the fit made again has no curve" : "the cached fit has no curve";
    if (ca) {
        const auto lines = [](const std::string& text) {
            std::vector<std::vector<std::string>> rows;
            std::istringstream in(text);
            for (std::string line; std::getline(in, line);) {
                std::istringstream words(line);
                rows.emplace_back();
                for (std::string w; words >> w;) rows.back().push_back(w);
            }
            return rows;
        };
        const auto ra = lines(*ca), rb = lines(*cb);
        if (ra.size() != rb.size()) return "its curve has " + std::to_string(rb.size()) + " lines made again, not " +
                                           std::to_string(ra.size());
        for (std::size_t k = 0; k < ra.size(); ++k) {
            bool same = ra[k].size() == rb[k].size() && (k > 0 || ra[k] == rb[k]);
            for (std::size_t c = 0; same && k > 0 && c < ra[k].size(); ++c)
                same = agree(std::stod(ra[k][c]), std::stod(rb[k][c]));
            if (!same) return "its curve differs at line " + std::to_string(k + 1);
        }
    }
    return "";
}

// `archive fits DIR --refitted CACHE`: the archive's cached fits against the
// same fits made again from its entries by the figure rules into the fit
// cache CACHE (make verify): every cached fit is made again (the same cache
// key: the same fit code, options and input bytes, collected from the
// entries) and agrees, parameter by parameter, with it.
int compareFits(const std::string& dir, const std::string& refitted) {
    namespace fs = std::filesystem;
    const auto keysIn = [](const fs::path& folder) {
        std::set<std::string> keys;
        if (fs::is_directory(folder))
            for (const auto& e : fs::directory_iterator(folder))
                if (e.path().extension() == ".json") keys.insert(e.path().stem().string());
        return keys;
    };
    if (!fs::is_directory(refitted))
        throw tapsim::InputError("option --refitted: " + refitted + " is not a folder (the fit cache of the fits made again)");
    const auto cached = keysIn(fs::path(dir) / "fits"), made = keysIn(refitted);
    std::vector<std::string> problems;
    std::size_t agreeing = 0;
    for (const auto& key : cached) {
        const fs::path file = fs::path(dir) / "fits" / (key + ".json");
        const auto j = tapsim::readFitResult(file.string());
        const std::string what = "fits/" + key + ".json (" + j.at("model").get<std::string>() + " fit of " +
                                 j.at("input").at("file").get<std::string>() + ")";
        if (!made.count(key)) {
            problems.push_back(what + ": not made again from the archived runs by the figure rules (another fit "
                               "code, options or input: refresh the fits, make archive-fits)");
            continue;
        }
        if (const std::string d = fitDifference(file, fs::path(refitted) / (key + ".json")); !d.empty())
            problems.push_back(what + ": " + d);
        else
            ++agreeing;
    }
    std::size_t uncached = 0;
    for (const auto& key : made) uncached += cached.count(key) ? 0 : 1;
    for (const auto& line : problems) std::cout << "archive fits: " << dir << ": PROBLEM " << line << "\n";
    std::cout << "archive fits: " << dir << ": " << agreeing << " of the " << cached.size()
              << " cached fits made again from the archived runs by the figure rules, every parameter, error and curve "
                 "as cached (to a relative "
              << tapsim::formatNumber(kFitTolerance) << ")";
    if (uncached > 0) std::cout << "; " << uncached << " fits the figures draw are not cached (make figures computes them)";
    std::cout << "\n";
    return problems.empty() ? 0 : 1;
}

int metadata(const std::string& outDir, const std::string& commit, const std::string& date,
             const std::string& entriesDir, const std::vector<std::string>& paths) {
    tapsim::checkDatasetOptions(commit, date);
    tapsim::checkDistinctFiles(paths, "the entries");
    std::vector<tapsim::EntrySummary> entries;
    for (const auto& path : paths) {
        const auto record = recordOf(path);
        const tapsim::RunFile entry(path);
        tapsim::EntrySummary e;
        e.name = std::filesystem::path(path).filename().string() + ".xz";
        e.compressedPath = (std::filesystem::path(entriesDir) / e.name).string();
        e.sceneName = record.at("scene_name");
        e.runIndex = entry.runIndex();
        e.seed = entry.seed();
        e.sceneSeed = entry.scene().seed;
        e.lastTap = record.at("last_tap");
        e.cpuSeconds = record.at("cpu_seconds");
        e.resultsDigest = record.at("results_digest");
        e.modelVersion = entry.modelVersion();
        entries.push_back(e);
    }
    tapsim::writeDatasetMetadata(outDir, commit, date, entries);
    return 0;
}
}  // namespace

int main(int argc, char** argv) {
    return tapsim::runMain("archive", [&] {
        CLI::App app{kAbout, "archive"};
        app.footer(kExit);
        app.require_subcommand(1);
        std::string run, analysis, entry, sceneFile, out, histogramTaps, positionTaps, outDir, commit, date, entriesDir, dir,
            model = tapsim::kModelVersion;
        std::vector<std::string> entries;
        const char* list = "\n(LIST: comma-separated taps T, ranges A:B or strided ranges A:B:S, inclusive)";

        auto* packing = app.add_subcommand("pack", "an archive entry from an analysed run")->description(kPack);
        packing->add_option("RUN.db", run, "the analysed run file")->type_name("")->required();
        packing->add_option("--analysis", analysis, "the run's analysis file (analyse --out); default: RUN.db's tables")
            ->type_name("FILE.db");
        packing->add_option("--scene", sceneFile, "the planned scene of the run")->type_name("SCENE.json")->required();
        packing->add_option("--out", out, "the entry to write")->type_name("ENTRY.db")->required();
        packing->add_option("--histogram-taps", histogramTaps, std::string("the taps whose pore histograms are kept") + list)
            ->type_name("LIST");
        packing->add_option("--position-taps", positionTaps,
                            std::string("the taps whose positions and arch members are kept") + list)
            ->type_name("LIST");

        auto* scening = app.add_subcommand("scene", "the scene to re-simulate an entry with")->description(kScene);
        scening->add_option("ENTRY.db", entry, "the (decompressed) entry")->type_name("")->required();
        scening->add_option("--out", out, "the scene to write")->type_name("SCENE.json")->required();

        auto* comparing = app.add_subcommand("compare", "an entry against its re-simulated run")->description(kCompare);
        comparing->add_option("ENTRY.db", entry, "the (decompressed) entry")->type_name("")->required();
        comparing->add_option("RUN.db", run, "the re-simulated, analysed run")->type_name("")->required();
        comparing->add_option("--analysis", analysis, "the run's analysis file (analyse --out); default: RUN.db's tables")
            ->type_name("FILE.db");

        auto* describing =
            app.add_subcommand("metadata", "DataCite and RO-Crate records of the entries")->description(kMetadata);
        describing->add_option("--out-dir", outDir, "where the records go")->type_name("DIR")->required();
        describing->add_option("--commit", commit, "the source commit")->type_name("ID")->required();
        describing->add_option("--date", date, "the publication date")->type_name("YYYY-MM-DD")->required();
        describing->add_option("--entries", entriesDir, "the folder of the compressed entries")->type_name("DIR")->required();
        describing->add_option("ENTRY.db", entries, "the (decompressed) entries")->type_name("")->required();

        auto* checking = app.add_subcommand("check", "an archive folder, without re-simulating it")->description(kCheck);
        checking->add_option("DIR", dir, "the archive folder")->type_name("")->required();
        checking->add_option("--model", model,
                             "the model version of the scenes in DIR/scenes without the\n"
                             "key \"model\" (default: the engine's current version)")
            ->type_name("VERSION");

        std::string refitted;
        auto* fitting = app.add_subcommand("fits", "an archive's cached fits against the same fits made again")
                            ->description(kFits);
        fitting->add_option("DIR", dir, "the archive folder")->type_name("")->required();
        fitting->add_option("--refitted", refitted, "the fit cache the figure rules fitted into (make verify)")
            ->type_name("CACHE")
            ->required();

        tapsim::parseOptions(app, argc, argv);
        for (const auto* sub : {packing, comparing})  // (an empty one would read as none: RUN.db's own tables)
            if (sub->parsed() && sub->count("--analysis") > 0)
                tapsim::checkGiven("--analysis", analysis, "the run's analysis file");
        if (packing->parsed()) {
            tapsim::checkOutput("--out", out, {run, analysis, sceneFile});
            return pack(run, analysis, sceneFile, out, histogramTaps, positionTaps);
        }
        if (scening->parsed()) {
            tapsim::checkOutput("--out", out, {entry});
            return scene(entry, out);
        }
        if (comparing->parsed()) return compare(entry, run, analysis);
        if (describing->parsed()) return metadata(outDir, commit, date, entriesDir, entries);
        if (fitting->parsed()) return compareFits(dir, refitted);
        tapsim::checkModelOption(model);
        return check(dir, model);
    });
}
