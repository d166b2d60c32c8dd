#include "ArchiveEntry.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <optional>
#include <sstream>
#include <vector>

#include "AnalysisSettings.h"
#include "AnalysisStore.h"
#include "AtomicFile.h"
#include "Errors.h"
#include "ItemList.h"
#include "JsonReader.h"
#include "RunFile.h"
#include "SceneFile.h"
#include "Sha256.h"
#include "Sqlite.h"

namespace tapsim {

namespace {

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
    for (const auto& item : splitList(list, where)) {
        std::vector<long> v;
        std::stringstream parts(item);
        for (std::string p; std::getline(parts, p, ':');) {
            long x = 0;
            const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), x);
            if (ec != std::errc() || end != p.data() + p.size() || p.empty() || x < -1)
                throw InputError(where + ": expected taps T, A:B or A:B:S (integers >= -1), got \"" +
                                         item + "\"");
            v.push_back(x);
        }
        if (v.size() > 3 || (v.size() == 3 && v[2] < 1) || (v.size() >= 2 && v[1] < v[0]))
            throw InputError(where + ": expected taps T, A:B or A:B:S with A <= B and S >= 1, got \"" +
                                     item + "\"");
        if (v.front() > lastTap || v[v.size() > 1 ? 1 : 0] > lastTap)
            throw InputError(where + ": \"" + item + "\" names taps the run does not hold (its taps: -1 to " +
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

std::vector<Column> tableColumns(Database& db, const std::string& schema, const std::string& table) {
    std::vector<Column> cols;
    Statement s(db, "PRAGMA " + schema + ".table_info(" + table + ")");
    while (s.step()) cols.push_back({s.text(1), s.text(2), s.integer(3) != 0, static_cast<int>(s.integer(5))});
    return cols;
}

bool hasTable(Database& db, const std::string& schema, const std::string& table) {
    Statement s(db, "SELECT 1 FROM " + schema + ".sqlite_master WHERE type = 'table' AND name = ?");
    s.bind(1, table);
    return s.step();
}

// The first tap of `condition` (tapCondition's, on taps -1 .. lastTap) at
// which `table` of `db` holds no row, if any (a table it lacks holds none).
std::optional<long> firstTapWithout(Database& db, const std::string& table, const std::string& condition,
                                    long lastTap) {
    const std::string held = hasTable(db, "main", table) ? " AND tap NOT IN (SELECT tap FROM main." + table + ")" : "";
    Statement s(db, "WITH RECURSIVE t(tap) AS (SELECT -1 UNION ALL SELECT tap + 1 FROM t WHERE tap < " +
                                std::to_string(lastTap) + ") SELECT tap FROM t WHERE (" + condition + ")" + held +
                                " ORDER BY tap LIMIT 1");
    if (!s.step()) return std::nullopt;
    return s.integer(0);
}

// The archived columns of a table as they are in `schema`.
std::vector<Column> archivedColumns(Database& db, const std::string& schema, const Archived& a) {
    const auto all = tableColumns(db, schema, a.table);
    if (std::string(a.columns) == "*") return all;
    std::vector<Column> cols;
    std::stringstream in(a.columns);
    for (std::string name; std::getline(in, name, ',');) {
        name.erase(0, name.find_first_not_of(' '));
        auto it = std::find_if(all.begin(), all.end(), [&](const Column& c) { return c.name == name; });
        if (it == all.end())
            throw InputError(db.path() + ": table " + a.table + " has no column " + name +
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
    if (analysedResultsDigest(analysisOption) != resultsDigest)
        throw InputError("option --analysis: " + analysisOption + " is the analysis of another run than " +
                                 runPath + " (its analysed_run.results_digest differs); analyse this run again "
                                 "(make analyses)");
    return analysisOption;
}

// Analysis tables are archived only for the observables the scene asks for
// (a run file may hold tables of an earlier analysis).
bool asked(const std::string& table, const std::vector<std::string>& observables) {
    if (!isAnalysisTable(table) || table == "analysis_settings") return true;
    for (const auto& o : observables) {
        const auto tables = analysisTablesOf(o);
        if (std::find(tables.begin(), tables.end(), table) != tables.end()) return true;
    }
    return false;
}

std::string observableCondition(const std::vector<std::string>& observables) {
    std::string sql = "observable IN (";
    for (std::size_t k = 0; k < observables.size(); ++k) sql += (k ? ", '" : "'") + observables[k] + "'";
    return sql + ")";
}

double totalCpuSeconds(Database& db, const std::string& schema) {
    Statement s(db, "SELECT total(cpu_seconds) FROM " + schema + ".timings");
    s.step();
    return s.number(0);
}
// The run of a pack request, checked: a complete run of the planned scene.
void checkRunOfScene(const RunFile& run, const SceneFile& scene, const PackRequest& r) {
    if (canonicalSimulation(scene) != canonicalSimulation(run.scene()) || scene.model != run.scene().model)
        throw InputError("option --scene: " + r.scenePath + " is not the scene of " + r.runPath);
    if (run.lastTap() != scene.taps)
        throw InputError(r.runPath + ": holds taps up to " + std::to_string(run.lastTap()) + " of " +
                         std::to_string(scene.taps) + "; finish it with `tap` first");
}

// The analysis at `analysisPath`, checked: every observable of `settings`
// analysed with them; a pore histogram at every tap of `histogramTaps` (a
// tapCondition) and, in the run, positions at every tap of `positionTaps`.
void checkPackable(const PackRequest& r, const std::string& analysisPath, const AnalysisSettings& settings,
                   const std::string& histogramTaps, const std::string& positionTaps, long lastTap) {
    Database db(analysisPath, Database::Mode::ReadOnly);
    for (const auto& o : settings.observables) {
        const bool has = hasTable(db, "main", "analysis_settings");
        std::optional<Statement> s;
        if (has) {
            s.emplace(db, "SELECT settings FROM analysis_settings WHERE observable = ?");
            s->bind(1, o);
        }
        if (!has || !s->step() || s->text(0) != settings.settingsOf(o))
            throw InputError(analysisPath + ": observable " + o + " is not analysed with the settings of " +
                             r.scenePath + "; run `analyse` (make analyses) first");
    }
    // The record names only taps the entry holds: histograms the analysis
    // has (of pores the scene asks for), positions the run keeps.
    const bool pores = asked("analysis_pore_histogram", settings.observables);
    if (const auto t = firstTapWithout(db, pores ? "analysis_pore_histogram" : "", histogramTaps, lastTap))
        throw InputError("option --histogram-taps: tap " + std::to_string(*t) + ": " + analysisPath +
                         " holds no pore histogram there" + (pores ? "" : " (its scene does not ask for pores)"));
    Database runDb(r.runPath, Database::Mode::ReadOnly);
    if (const auto t = firstTapWithout(runDb, "snapshots", positionTaps, lastTap))
        throw InputError("option --position-taps: tap " + std::to_string(*t) + ": the run keeps no positions "
                         "there (" + r.runPath + ": its scene's keep_positions)");
}

// Writes the entry: the run's keys with the record, then every archived
// table the run has (analysis tables from `analysisPath`, of the observables
// the scene asks for) with its archived columns and rows, in one transaction.
void writeEntry(const PackRequest& r, const std::string& analysisPath, nlohmann::json record,
                const std::vector<std::string>& observables, const std::string& histogramTaps,
                const std::string& positionTaps) {
    writeThroughTemporary(r.out, [&](const std::string& tmp) {
        Database db(tmp, Database::Mode::Create);
        Statement attach(db, "ATTACH DATABASE ? AS src");
        attach.bind(1, r.runPath);
        attach.step();
        // the analysis tables' schema: the run's own, or the analysis file's
        const std::string ana = r.analysisPath.empty() ? "src" : "ana";
        if (!r.analysisPath.empty()) {
            Statement attachAnalysis(db, "ATTACH DATABASE ? AS ana");
            attachAnalysis.bind(1, analysisPath);
            attachAnalysis.step();
        }
        record["cpu_seconds"] = totalCpuSeconds(db, "src");
        db.exec("BEGIN");
        db.exec("CREATE TABLE main.run (key TEXT PRIMARY KEY, value TEXT NOT NULL) WITHOUT ROWID");
        db.exec("INSERT INTO main.run SELECT key, value FROM src.run ORDER BY key");
        Statement recordRow(db, "INSERT INTO main.run VALUES ('archive', ?)");
        recordRow.bind(1, canonicalJson(record));
        recordRow.step();
        for (const auto& a : kArchived) {
            const std::string from = isAnalysisTable(a.table) ? ana : "src";
            if (!hasTable(db, from, a.table) || !asked(a.table, observables)) continue;
            const auto cols = archivedColumns(db, from, a);
            db.exec(createStatement(a.table, cols));
            const bool settingsTable = std::string(a.table) == "analysis_settings";
            db.exec("INSERT INTO main." + std::string(a.table) + " " +
                    selectRows(a, cols, from, histogramTaps, positionTaps,
                               settingsTable ? observableCondition(observables) : ""));
        }
        db.exec("COMMIT");
        db.exec("DETACH DATABASE src");
        if (!r.analysisPath.empty()) db.exec("DETACH DATABASE ana");
    });
}

// What is wrong with the analysis tables of an entry (empty if nothing): the
// analysis part of entryGap.
std::string analysisGap(Database& db, const nlohmann::json& record, long lastTap) {
    const auto observables = readAnalysisSettings(record.at("analysis"), "its record").observables;
    const std::string histogramTaps = tapCondition(record.at("histogram_taps"), "histogram_taps", lastTap);
    const std::string positionTaps = tapCondition(record.at("position_taps"), "position_taps", lastTap);
    for (const auto& a : kArchived) {
        const std::string table = a.table;
        if (!isAnalysisTable(table) || table == "analysis_settings" || !asked(table, observables)) continue;
        if (!hasTable(db, "main", table)) return "lacks table " + table + " of the observables it was analysed for";
        const long last = table == "analysis_mobility" ? lastTap - 1 : lastTap;
        const std::string kept = "tap >= 0 AND tap <= " + std::to_string(last) + " AND (" +
                                 (a.rows == Rows::All ? "1" : a.rows == Rows::HistogramTaps ? histogramTaps : positionTaps) + ")";
        Statement outside(db, "SELECT tap FROM " + table + " WHERE NOT (" + kept + ") LIMIT 1");
        if (outside.step())
            return "its table " + table + " holds a row at tap " + std::to_string(outside.integer(0)) +
                   ", which the entry does not keep";
        if (a.rows == Rows::PositionTaps) {
            Statement members(db, "SELECT a.tap FROM analysis_arches a WHERE (" + positionTaps +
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
        Statement perTap(db, "SELECT min(n), max(n) FROM (SELECT count(*) AS n FROM " + table + " GROUP BY tap)");
        if (perTap.step() && perTap.integer(0) != perTap.integer(1))
            return "its table " + table + " holds " + std::to_string(perTap.integer(0)) + " rows at one tap and " +
                   std::to_string(perTap.integer(1)) + " at another";
    }
    return "";
}

// SHA-256 of the archived rows of each table (timings excepted: they are
// not results) with tap <= lastTap, by table, the first the run table
// without the record. The analysis tables are read from `analysisSchema` (a
// run's analysis file, or the run itself), the others from `schema`; the
// tables are those `reference` holds.
std::vector<std::pair<std::string, std::string>> rowsDigests(Database& db, const std::string& schema,
                                                             const std::string& analysisSchema,
                                                             const std::string& reference, const nlohmann::json& record,
                                                             int lastTap) {
    // (the entry's own lists, checked against its run when it was packed)
    const long entryLastTap = record.at("last_tap");
    const std::string histogramTaps = tapCondition(record.at("histogram_taps"), "histogram_taps", entryLastTap);
    const std::string positionTaps = tapCondition(record.at("position_taps"), "position_taps", entryLastTap);
    std::vector<std::pair<std::string, std::string>> digests;
    const auto digest = [&](const std::string& table, const std::string& sql) {
        Sha256 h;
        Statement s(db, sql);
        hashRows(h, s.get());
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

}  // namespace

void packEntry(const PackRequest& r) {
    const RunFile run(r.runPath);
    if (!run.archiveRecord().empty()) throw InputError(r.runPath + ": is an archive entry already");
    const std::string histogramTaps = tapCondition(r.histogramTaps, "option --histogram-taps", run.lastTap());
    const std::string positionTaps = tapCondition(r.positionTaps, "option --position-taps", run.lastTap());
    const SceneFile scene = readScene(r.scenePath);
    checkRunOfScene(run, scene, r);
    const auto settings = readAnalysisSettings(scene.analysis, r.scenePath);
    const std::string resultsDigest = run.resultsDigest();
    const std::string analysisPath = analysisOf(r.runPath, r.analysisPath, resultsDigest);
    checkPackable(r, analysisPath, settings, histogramTaps, positionTaps, run.lastTap());
    const nlohmann::json record = {{"format", kArchiveFormat},
                                   {"scene_name", std::filesystem::path(r.scenePath).stem().string()},
                                   {"source", std::filesystem::path(r.runPath).filename().string()},
                                   {"last_tap", run.lastTap()},
                                   {"results_digest", resultsDigest},
                                   {"analysis_digest", analysisDigest(analysisPath, settings.observables)},
                                   {"analysis", scene.analysis},
                                   {"histogram_taps", r.histogramTaps},
                                   {"position_taps", r.positionTaps}};
    writeEntry(r, analysisPath, record, settings.observables, histogramTaps, positionTaps);
}

nlohmann::json entryRecord(const std::string& entryPath) {
    const RunFile entry(entryPath);
    if (entry.archiveRecord().empty())
        throw InputError(entryPath + ": is a run file, not an archive entry (run key \"archive\" missing)");
    const std::string where = entryPath + ": run key \"archive\"";
    const auto record = parseJson(entry.archiveRecord(), where);
    const auto refuse = [&](const std::string& key, const char* expected) {
        throw InputError(where + ": key " + key + ": expected " + expected +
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

nlohmann::json entrySceneToResimulate(const std::string& entryPath) {
    const auto record = entryRecord(entryPath);
    const RunFile entry(entryPath);
    nlohmann::json s = entry.scene().simulation;
    s["analysis"] = record.at("analysis");
    s["model"] = entry.scene().model;
    // The number of runs does not determine a run, and the entry does not
    // record it; the run re-simulated must be one of them.
    s["runs"] = entry.runIndex() + 1;
    return s;
}

EntryComparison compareWithEntry(const std::string& entryPath, const std::string& runPath,
                                 const std::string& analysisOption) {
    const auto record = entryRecord(entryPath);
    const RunFile run(runPath);
    if (!run.archiveRecord().empty()) throw InputError(runPath + ": is an archive entry, not a run");
    EntryComparison c;
    c.lastTap = run.lastTap();
    if (c.lastTap > record.at("last_tap").get<int>()) throw InputError(runPath + ": has more taps than " + entryPath);

    Database db(entryPath, Database::Mode::ReadOnly);
    Statement attach(db, "ATTACH DATABASE ? AS run");
    attach.bind(1, runPath);
    attach.step();
    // the run's analysis: its analysis file, or its own tables
    const std::string analysisPath = analysisOf(runPath, analysisOption, run.resultsDigest());
    Statement attachAnalysis(db, "ATTACH DATABASE ? AS ana");
    attachAnalysis.bind(1, analysisPath);
    attachAnalysis.step();
    for (const auto& a : kArchived) {
        const bool analysisTable = isAnalysisTable(a.table);
        if (hasTable(db, "main", a.table) && !hasTable(db, analysisTable ? "ana" : "run", a.table))
            throw InputError((analysisTable ? analysisPath : runPath) + ": has no table " + a.table +
                             " (analyse the run with the entry's scene)");
    }
    const auto archived = rowsDigests(db, "main", "main", "main", record, c.lastTap),
               rerun = rowsDigests(db, "run", "ana", "main", record, c.lastTap);
    const auto add = [](std::string& list, const std::string& table) { list += (list.empty() ? "" : ", ") + table; };
    for (std::size_t k = 0; k < archived.size(); ++k) {
        if (archived[k].first != "run") add(c.tables, archived[k].first);  // (the run table: the run's keys)
        if (archived[k].second != rerun[k].second) add(c.differ, archived[k].first);
    }
    c.fullLength = c.lastTap == record.at("last_tap").get<int>();
    if (c.fullLength) {
        c.resultsIdentical = run.resultsDigest() == record.at("results_digest").get<std::string>();
        const auto observables = readAnalysisSettings(record.at("analysis"), entryPath).observables;
        c.analysisIdentical = analysisDigest(analysisPath, observables) == record.at("analysis_digest").get<std::string>();
    }
    return c;
}

std::string entryGap(const std::string& entryPath, const nlohmann::json& record, long sceneTaps) {
    Database db(entryPath, Database::Mode::ReadOnly);
    Statement taps(db, "SELECT count(*), min(tap), max(tap) FROM taps");
    taps.step();
    if (taps.integer(1) != -1 || taps.integer(2) != sceneTaps || taps.integer(0) != sceneTaps + 2 ||
        record.at("last_tap") != sceneTaps)
        return "does not hold every tap -1.." + std::to_string(sceneTaps) + " of its scene";
    return analysisGap(db, record, sceneTaps);
}

}  // namespace tapsim
