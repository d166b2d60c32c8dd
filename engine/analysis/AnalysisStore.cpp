#include "AnalysisStore.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>

#include <sqlite3.h>

#include "Errors.h"
#include "FreeVolumes.h"
#include "JsonReader.h"
#include "Mobility.h"
#include "Scene.h"
#include "Sha256.h"
#include "Sqlite.h"
#include "TableReader.h"

namespace tapsim {

namespace {

// The columns n0 .. n<bound> of analysis_contacts, four to a line: N_c^(p)
// up to the packing's contact bound (6 for equal disks).
std::string contactFractionColumns(int bound) {
    std::string columns = "  ";
    for (int p = 0; p <= bound; ++p)
        columns += "n" + std::to_string(p) + " REAL NOT NULL," + (p == bound ? "" : p % 4 == 3 ? "\n  " : " ");
    return columns + " -- N_c^(p): fraction of bulk disks with p contacts\n";
}

// Each observable's tables, with their units (data/README.md), for packings
// whose disks hold at most contactBound contacts (Contacts.h).
std::map<std::string, std::vector<std::pair<std::string, std::string>>> tableSchemas(int contactBound = 6) {
    return {
        {"rho", {{"analysis_rho", R"sql(CREATE TABLE analysis_rho (
  tap INTEGER PRIMARY KEY,
  rho REAL NOT NULL,                -- disk area inside the window / window area
  disk_area REAL NOT NULL,          -- exact disk area inside the window, L^2
  disks_in_window INTEGER NOT NULL, -- disks whose centre lies in the window
  x_lo REAL NOT NULL, x_hi REAL NOT NULL, y_lo REAL NOT NULL, y_hi REAL NOT NULL, -- the window, L
  packing_height REAL NOT NULL      -- free surface h_s (lowest column top), L
))sql"}}},
        {"mobility", {{"analysis_mobility", R"sql(CREATE TABLE analysis_mobility (
  tap INTEGER PRIMARY KEY,          -- t >= 0; mu(t) uses taps t and t + 1
  mobility REAL NOT NULL            -- -(com_height(t+1) - com_height(t)) / d, d per tap
))sql"}}},
        {"contacts", {{"analysis_contacts", R"sql(CREATE TABLE analysis_contacts (
  tap INTEGER NOT NULL,
  cutoff REAL NOT NULL,             -- d_c, in d
  bulk_disks INTEGER NOT NULL,      -- disks with centre in the bulk window
  mean_coordination REAL NOT NULL,  -- <N_c> over the bulk disks
)sql" + contactFractionColumns(contactBound) + R"sql(  PRIMARY KEY (tap, cutoff)
))sql"}}},
        {"pores",
         {{"analysis_pores", R"sql(CREATE TABLE analysis_pores (
  tap INTEGER PRIMARY KEY,
  triangles INTEGER NOT NULL,       -- finite Delaunay triangles
  bulk_triangles INTEGER NOT NULL,  -- all three corners in the bulk window
  bulk_area REAL NOT NULL,          -- their total area, L^2
  pore_area REAL NOT NULL,          -- their total pore area, L^2
  below_range INTEGER NOT NULL,     -- bulk triangles with v < 0
  above_range INTEGER NOT NULL,     -- bulk triangles with v >= 2
  tail_from REAL NOT NULL,          -- v0_pore is fitted to v >= tail_from
  tail_count INTEGER NOT NULL,      -- bulk triangles with v >= tail_from
  v0_pore REAL,                     -- P(v) ~ exp(-v / v0_pore), maximum likelihood; NULL if too few
  v0_pore_error REAL                -- its standard error
))sql"},
          {"analysis_pore_histogram", R"sql(CREATE TABLE analysis_pore_histogram (
  tap INTEGER NOT NULL,
  bin INTEGER NOT NULL,             -- 0 .. 399
  v_lo REAL NOT NULL,               -- v_lo <= v < v_hi, v = A_triangle / v_d - 1/2
  v_hi REAL NOT NULL,
  count INTEGER NOT NULL,           -- bulk triangles
  PRIMARY KEY (tap, bin)
))sql"}}},
        {"arches",
         {{"analysis_arches", R"sql(CREATE TABLE analysis_arches (
  tap INTEGER PRIMARY KEY,
  arches INTEGER NOT NULL,          -- groups of >= 2 mutually stable disks
  disks_in_arches INTEGER NOT NULL,
  share REAL NOT NULL,              -- disks_in_arches / N
  mean_size REAL,                   -- disks per arch; NULL without arches
  largest INTEGER NOT NULL,         -- disks in the largest arch (0 without arches)
  unsupported INTEGER NOT NULL      -- disks without a support on both sides
))sql"},
          {"analysis_arch_members", R"sql(CREATE TABLE analysis_arch_members (
  tap INTEGER NOT NULL,
  disk INTEGER NOT NULL,            -- disk index (the same disk in every snapshot)
  arch INTEGER NOT NULL,            -- arch number within the tap, ordered by lowest disk index
  size INTEGER NOT NULL,            -- disks in this arch
  support_left INTEGER NOT NULL,    -- disk index, or -2 floor, -3 left wall, -4 right wall
  support_right INTEGER NOT NULL,
  PRIMARY KEY (tap, disk)
))sql"}}},
        {"order", {{"analysis_order", R"sql(CREATE TABLE analysis_order (
  tap INTEGER NOT NULL,
  region TEXT NOT NULL,             -- floor (below the bulk window), walls (beside it), bulk (inside it)
  disks INTEGER NOT NULL,           -- disk centres in the region
  mean_psi6 REAL,                   -- mean |psi6_j|; NULL without disks
  ordered_fraction REAL,            -- share of its disks with |psi6_j| >= ordered_from
  global_psi6 REAL,                 -- |mean psi6_j| over its disks
  PRIMARY KEY (tap, region)
))sql"}}},
    };
}

const char* kSettingsSchema = R"sql(CREATE TABLE IF NOT EXISTS analysis_settings (
  observable TEXT PRIMARY KEY,      -- rho, mobility, contacts, pores, arches, order
  settings TEXT NOT NULL            -- canonical JSON of the settings its tables were made with
))sql";

void insertRho(Database& db, const std::vector<TapAnalysis>& taps) {
    Statement s(db, "INSERT INTO analysis_rho VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
    for (const auto& t : taps) {
        const auto& w = t.packing.window;
        const auto& f = t.packing.rho.value();
        s.insert(t.tap, f.rho, f.diskArea, f.disksInWindow, w.rect.xLo, w.rect.xHi, w.rect.yLo, w.rect.yHi,
                 w.surfaceHeight);
    }
}

void insertContacts(Database& db, const std::vector<TapAnalysis>& taps, int contactBound) {
    std::string values = "?, ?, ?, ?";
    for (int p = 0; p <= contactBound; ++p) values += ", ?";
    Statement s(db, "INSERT INTO analysis_contacts VALUES (" + values + ")");
    for (const auto& t : taps)
        for (const auto& c : t.packing.contacts) {
            s.bind(1, t.tap);
            s.bind(2, c.cutoff);
            s.bind(3, c.bulkDisks);
            s.bind(4, c.meanCoordination);
            for (int p = 0; p <= contactBound; ++p)  // (a packing of a smaller bound has no disk with p contacts)
                s.bind(5 + p, p < static_cast<int>(c.fraction.size()) ? c.fraction[static_cast<std::size_t>(p)] : 0.0);
            s.step();
            s.reset();
        }
}

void insertPores(Database& db, const std::vector<TapAnalysis>& taps, double tailFrom) {
    Statement s(db, "INSERT INTO analysis_pores VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    Statement h(db, "INSERT INTO analysis_pore_histogram VALUES (?, ?, ?, ?, ?)");
    for (const auto& t : taps) {
        const PoreStatistics& p = t.packing.pores.value();
        s.insert(t.tap, p.triangles, p.bulkTriangles, p.bulkArea, p.poreArea, p.histogram.below,
                 p.histogram.above, tailFrom, p.tail.count, p.tail.v0, p.tail.error);
        for (int k = 0; k < kFreeVolumeBins; ++k)
            h.insert(t.tap, k, k * kFreeVolumeBinWidth, (k + 1) * kFreeVolumeBinWidth, p.histogram.count[k]);
    }
}

void insertOrder(Database& db, const std::vector<TapAnalysis>& taps) {
    Statement s(db, "INSERT INTO analysis_order VALUES (?, ?, ?, ?, ?, ?)");
    const auto orNull = [](double x) { return std::isnan(x) ? std::nullopt : std::optional<double>(x); };
    for (const auto& t : taps)
        for (std::size_t k = 0; k < kOrderRegions.size(); ++k) {
            const RegionOrder& r = t.packing.order.value().regions[k];
            s.insert(t.tap, std::string(kOrderRegions[k]), r.disks, orNull(r.meanPsi6), orNull(r.orderedFraction),
                     orNull(r.globalPsi6));
        }
}

void insertArches(Database& db, const std::vector<TapAnalysis>& taps, int diskCount) {
    Statement s(db, "INSERT INTO analysis_arches VALUES (?, ?, ?, ?, ?, ?, ?)");
    Statement m(db, "INSERT INTO analysis_arch_members VALUES (?, ?, ?, ?, ?, ?)");
    for (const auto& t : taps) {
        const ArchAnalysis& a = t.packing.arches.value();
        int members = 0, largest = 0;
        for (const auto& arch : a.arches) {
            members += static_cast<int>(arch.size());
            largest = std::max(largest, static_cast<int>(arch.size()));
        }
        const int count = static_cast<int>(a.arches.size());
        s.insert(t.tap, count, members, static_cast<double>(members) / diskCount,
                 count ? std::optional<double>(static_cast<double>(members) / count) : std::nullopt, largest,
                 a.unsupported);
        for (int k = 0; k < count; ++k)
            for (int disk : a.arches[k])
                m.insert(t.tap, disk, k, static_cast<int>(a.arches[k].size()), a.supports[disk].left,
                         a.supports[disk].right);
    }
}

}  // namespace

std::vector<std::pair<int, double>> readComHeights(const std::string& runPath, double d) {
    Database db(runPath, Database::Mode::ReadOnly);
    Statement s(db, "SELECT tap, com_height FROM taps WHERE tap >= 0 ORDER BY tap");
    std::vector<std::pair<int, double>> rows;
    const double lowest = (0.5 - kPackingTolerance) * d;  // (as checkedPacking allows a centre)
    while (s.step()) {
        const int tap = sqlite3_column_int(s.get(), 0);
        if (sqlite3_column_type(s.get(), 1) != SQLITE_FLOAT || !std::isfinite(s.number(1)) || s.number(1) < lowest)
            throw InputError(runPath + ": taps.com_height of tap " + std::to_string(tap) + " is \"" + s.text(1) +
                             "\", not a finite number of at least d / 2 = " + formatNumber(0.5 * d) +
                             " L (no centre is below it): the file is damaged; re-create it with settle");
        rows.emplace_back(tap, s.number(1));
    }
    return rows;
}

std::vector<std::pair<int, double>> readRhoSeries(const std::string& runPath) {
    Database db(runPath, Database::Mode::ReadOnly);
    Statement s(db, "SELECT tap, rho FROM analysis_rho ORDER BY tap");
    std::vector<std::pair<int, double>> rows;
    while (s.step()) rows.emplace_back(static_cast<int>(s.integer(0)), s.number(1));
    if (rows.empty()) throw InputError(runPath + ": no rho(t) (table analysis_rho is empty): run analyse on it");
    return rows;
}

namespace {
// A query of a run's pores, its failures told with the question whether
// `analyse` computed them.
void forEachPoreRow(const std::string& runPath, const std::string& sql,
                    const std::function<void(const std::vector<Cell>&)>& row) {
    try {
        forEachRow(runPath, sql, {}, row);
    } catch (const TableReadError& e) {
        throw InputError(readFailure(runPath, e, "has `analyse` computed the pores of this run?"));
    }
}

// `range` as an SQL condition on column tap (only integers go in).
std::string tapsOf(const TapRange& range) {
    const std::string first = std::to_string(range.first);
    return " WHERE tap >= " + first + " AND tap <= " + std::to_string(range.last) +
           (range.step ? " AND (tap - " + first + ") % " + std::to_string(range.step) + " = 0" : "");
}
}  // namespace

std::string readPoreSettings(const std::string& runPath) {
    std::string settings;
    forEachPoreRow(runPath, "SELECT settings FROM analysis_settings WHERE observable = 'pores'",
                   [&](const std::vector<Cell>& cells) { settings = cells[0].text; });
    return settings;
}

std::set<double> tapIntensities(const std::string& runPath, const TapRange& range) {
    std::set<double> xis;
    forEachPoreRow(runPath, "SELECT DISTINCT xi FROM taps" + tapsOf(range),
                   [&](const std::vector<Cell>& cells) { xis.insert(cells[0].number); });
    return xis;
}

std::map<long long, std::vector<long long>> readPoreHistograms(const std::string& runPath, const TapRange& range) {
    std::map<long long, std::vector<long long>> counts;
    forEachPoreRow(runPath, "SELECT tap, bin, count FROM analysis_pore_histogram" + tapsOf(range),
                   [&](const std::vector<Cell>& cells) {
                       const auto tap = static_cast<long long>(cells[0].number), bin = static_cast<long long>(cells[1].number);
                       if (bin < 0 || bin >= kFreeVolumeBins)
                           throw InputError(runPath + ": analysis_pore_histogram, tap " + std::to_string(tap) + ": bin " +
                                            std::to_string(bin) + " outside 0.." + std::to_string(kFreeVolumeBins - 1));
                       auto& bins = counts[tap];
                       bins.resize(kFreeVolumeBins, 0);
                       bins[static_cast<std::size_t>(bin)] += static_cast<long long>(cells[2].number);
                   });
    return counts;
}

std::vector<MobilityRow> mobilitySeries(const std::vector<std::pair<int, double>>& comHeights, double d) {
    std::vector<MobilityRow> rows;
    for (std::size_t k = 0; k + 1 < comHeights.size(); ++k)
        if (comHeights[k + 1].first == comHeights[k].first + 1)
            rows.push_back({comHeights[k].first, mobility(comHeights[k].second, comHeights[k + 1].second, d)});
    return rows;
}

void writeAnalysisTables(const std::string& runPath, const AnalysisSettings& settings,
                         const std::vector<TapAnalysis>& taps, const std::vector<MobilityRow>& mobility,
                         int diskCount) {
    Database db(runPath, Database::Mode::ReadWrite);
    std::size_t contactColumns = 7;  // N_c^(0..6) of equal disks, or more (Contacts.h, contactBound)
    for (const auto& t : taps)
        for (const auto& c : t.packing.contacts) contactColumns = std::max(contactColumns, c.fraction.size());
    const auto schemas = tableSchemas(static_cast<int>(contactColumns) - 1);
    db.exec("BEGIN IMMEDIATE");
    try {
        db.exec(kSettingsSchema);
        Statement setting(db, "INSERT OR REPLACE INTO analysis_settings VALUES (?, ?)");
        for (const auto& observable : settings.observables) {
            for (const auto& [table, schema] : schemas.at(observable)) {
                db.exec("DROP TABLE IF EXISTS " + table);
                db.exec(schema);
            }
            setting.insert(observable, settings.settingsOf(observable));
            if (observable == "rho") insertRho(db, taps);
            if (observable == "contacts") insertContacts(db, taps, static_cast<int>(contactColumns) - 1);
            if (observable == "pores") insertPores(db, taps, settings.tailFrom);
            if (observable == "arches") insertArches(db, taps, diskCount);
            if (observable == "order") insertOrder(db, taps);
            if (observable == "mobility") {
                Statement s(db, "INSERT INTO analysis_mobility VALUES (?, ?)");
                for (const auto& row : mobility) s.insert(row.tap, row.mobility);
            }
        }
    } catch (...) {
        db.exec("ROLLBACK");
        throw;
    }
    db.exec("COMMIT");
}

ArchMembers readArchMembers(const std::string& runPath, int tap, int diskCount) {
    Database db(runPath, Database::Mode::ReadOnly);
    const std::int64_t n = diskCount;
    const auto damaged = [&](const std::string& what) {
        throw InputError(runPath + ": analysis_arch_members at tap " + std::to_string(tap) + ": " + what +
                         ": the file is damaged; analyse the run again");
    };
    Statement s(db, "SELECT disk, arch, support_left, support_right FROM analysis_arch_members WHERE tap = ?");
    s.bind(1, tap);
    ArchMembers m;
    std::map<int, int> sizes;  // arch -> its members
    while (s.step()) {
        const std::int64_t disk = s.integer(0), left = s.integer(2), right = s.integer(3);
        const auto support = [n](std::int64_t k) { return (k >= kRightWall && k <= kFloor) || (k >= 0 && k < n); };
        if (disk < 0 || disk >= n || !support(left) || !support(right))
            damaged("disk " + std::to_string(disk) + " with supports " + std::to_string(left) + ", " +
                    std::to_string(right) + ", expected disks 0.." + std::to_string(n - 1) +
                    " and supports among them or -2, -3, -4 (floor, walls)");
        const int arch = static_cast<int>(s.integer(1));
        m[static_cast<int>(disk)] = {arch, static_cast<int>(left), static_cast<int>(right)};
        ++sizes[arch];
    }
    int largest = 0;
    for (const auto& [arch, size] : sizes) largest = std::max(largest, size);
    Statement a(db, "SELECT arches, disks_in_arches, largest FROM analysis_arches WHERE tap = ?");
    a.bind(1, tap);
    const std::string counted = std::to_string(sizes.size()) + " arches of " + std::to_string(m.size()) +
                                " disks in all, the largest of " + std::to_string(largest);
    if (!a.step()) damaged(counted + ", but analysis_arches has no row of this tap");
    if (a.integer(0) != static_cast<std::int64_t>(sizes.size()) || a.integer(1) != static_cast<std::int64_t>(m.size()) ||
        a.integer(2) != largest)
        damaged(counted + ", but analysis_arches counts " + a.text(0) + " arches of " + a.text(1) +
                " disks, the largest of " + a.text(2));
    return m;
}

void createAnalysisFile(const std::string& path, const std::string& runName, const std::string& resultsDigest) {
    Database db(path, Database::Mode::Create);
    db.exec("BEGIN IMMEDIATE");
    db.exec("CREATE TABLE analysed_run (key TEXT PRIMARY KEY, value TEXT NOT NULL) WITHOUT ROWID");
    Statement s(db, "INSERT INTO analysed_run VALUES (?, ?)");
    s.insert(std::string("results_digest"), resultsDigest);
    s.insert(std::string("run"), runName);
    db.exec("COMMIT");
}

std::string analysedResultsDigest(const std::string& path) {
    Database db(path, Database::Mode::ReadOnly);
    Statement t(db, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'analysed_run'");
    if (!t.step())
        throw InputError(path + ": no table analysed_run, so not an analysis file (analyse RUN.db --out " + path +
                         " makes one)");
    Statement s(db, "SELECT value FROM analysed_run WHERE key = 'results_digest'");
    if (!s.step())
        throw InputError(path + ": analysed_run has no key results_digest: the file is damaged; delete it and "
                         "analyse the run again");
    return s.text(0);
}

std::vector<std::string> analysisTablesOf(const std::string& observable) {
    std::vector<std::string> names;
    const auto schemas = tableSchemas();
    const auto it = schemas.find(observable);
    if (it != schemas.end())
        for (const auto& t : it->second) names.push_back(t.first);
    return names;
}

std::string analysisDigest(const std::string& runPath, const std::vector<std::string>& observables) {
    std::vector<std::string> wanted;
    for (const auto& o : observables)
        for (const auto& t : analysisTablesOf(o)) wanted.push_back(t);
    Database db(runPath, Database::Mode::ReadOnly);
    Sha256 h;
    int hashed = 0;
    Statement tables(db, "SELECT name, sql FROM sqlite_master WHERE type = 'table' AND name LIKE 'analysis\\_%' "
                         "ESCAPE '\\' ORDER BY name");
    while (tables.step()) {
        const std::string name = reinterpret_cast<const char*>(sqlite3_column_text(tables.get(), 0));
        if (!observables.empty() && name != "analysis_settings" &&
            std::find(wanted.begin(), wanted.end(), name) == wanted.end())
            continue;
        h.update(name + '\0' + reinterpret_cast<const char*>(sqlite3_column_text(tables.get(), 1)) + '\0');
        Statement count(db, "SELECT * FROM " + name + " LIMIT 0");
        const int columns = sqlite3_column_count(count.get());
        std::string order;
        for (int c = 1; c <= columns; ++c) order += (c > 1 ? ", " : "") + std::to_string(c);
        std::string only;  // analysis_settings: the rows of the observables asked for
        if (!observables.empty() && name == "analysis_settings")
            for (const auto& o : observables) only += (only.empty() ? " WHERE observable IN ('" : ", '") + o + "'";
        Statement rows(db, "SELECT * FROM " + name + (only.empty() ? "" : only + ")") + " ORDER BY " + order);
        hashRows(h, rows.get());
        ++hashed;
    }
    if (hashed == 0) throw InputError(runPath + ": holds no analysis tables; analyse it first");
    return h.hexDigest();
}

}  // namespace tapsim
