#include "RunFile.h"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

#include <sqlite3.h>

#include "Errors.h"
#include "JsonReader.h"
#include "ModelVersion.h"
#include "Random.h"
#include "Sha256.h"
#include "Sqlite.h"
#include "System.h"

namespace tapsim {

namespace {

// The taps table: model 2's columns, and for later models the counts of
// every stopping path (engine/StoppingRules.h). Run files of each version
// keep its schema (model 2 without those counts; before model 4 the seventh
// column was cell_crossings), so their results digests are unchanged.
const char* kTapColumns = R"sql(
  tap INTEGER PRIMARY KEY,          -- -1 settled from rest, 0 zero tap, then 1, 2, ...
  xi REAL NOT NULL,                 -- intensity of this tap (dimensionless)
  events INTEGER NOT NULL,          -- events taken from the calendar, all kinds
  disk_collisions INTEGER NOT NULL, -- moving with moving disk
  obstacle_collisions INTEGER NOT NULL, -- moving with stopped disk
  wall_collisions INTEGER NOT NULL, -- floor and side walls
  shell_exits INTEGER NOT NULL,     -- a disk left its neighbourhood (list rebuilt)
  stale_predictions INTEGER NOT NULL, -- events found out of date when they came up
  zeno_slowdowns INTEGER NOT NULL,  -- slow-downs by 3 of the study's rule (model 2: of its rule)
  detachments INTEGER NOT NULL,
  stopped_by_energy INTEGER NOT NULL,
  stopped_outright INTEGER NOT NULL, -- the study's last resort (model 2: its rule's)
  max_overlap REAL NOT NULL,        -- largest overlap at a contact, in units of d
  settle_time REAL NOT NULL,        -- simulated time to rest, sqrt(L/g)
  com_height REAL NOT NULL          -- mean centre height, L
)sql";
const char* kPathColumns = R"sql(,
  net_slowdowns INTEGER NOT NULL,   -- slow-downs by 3 of the safety net
  net_stopped INTEGER NOT NULL,     -- the safety net's last resort (stopped_by_energy + stopped_outright + net_stopped = N)
  detached_disks INTEGER NOT NULL,  -- disks detached at least once in this tap
  slowed_disks INTEGER NOT NULL,    -- disks slowed down by the study's rule at least once
  net_slowed_disks INTEGER NOT NULL, -- disks slowed down by the safety net at least once
  study_run_collisions INTEGER NOT NULL, -- collisions in the Zeno runs the study's rule ended
  net_run_collisions INTEGER NOT NULL    -- collisions in the Zeno runs the safety net ended)sql";
constexpr int kTapColumnCount = 15, kPathColumnCount = 7;

const char* kTables = R"sql(
CREATE TABLE snapshots (tap INTEGER PRIMARY KEY, positions BLOB NOT NULL);
CREATE TABLE state (id INTEGER PRIMARY KEY CHECK (id = 0), tap INTEGER NOT NULL, positions BLOB NOT NULL);
CREATE TABLE timings (tap INTEGER PRIMARY KEY, cpu_seconds REAL NOT NULL, host TEXT NOT NULL);
)sql";

// A scene's frames (key "frames"): the positions of one tap's settling at
// fixed spans of time.
const char* kFramesTable = R"sql(
CREATE TABLE frames (tap INTEGER NOT NULL, frame INTEGER NOT NULL, time REAL NOT NULL, positions BLOB NOT NULL,
                     PRIMARY KEY (tap, frame));
)sql";

// Format 2: a mixture's bodies.
const char* kBodiesTable = R"sql(
CREATE TABLE bodies (disk INTEGER PRIMARY KEY, radius REAL NOT NULL, mass REAL NOT NULL, inertia REAL NOT NULL,
                     species INTEGER NOT NULL);
)sql";

bool countsPaths(const std::string& model) { return model != kModel2Version; }

// The schema of the run files this engine makes (of the current model version).
std::string schema() {
    return std::string("CREATE TABLE run (key TEXT PRIMARY KEY, value TEXT NOT NULL);\nCREATE TABLE taps (") +
           kTapColumns + kPathColumns + "\n);" + kTables;
}

bool fileExists(const std::string& path) {
    struct stat st{};
    return stat(path.c_str(), &st) == 0;
}

std::string hostName() {
    char buf[256] = {};
    gethostname(buf, sizeof buf - 1);
    return buf;
}

void appendLittleEndian(std::string& out, std::uint64_t bits) {
    for (int k = 0; k < 8; ++k) out += static_cast<char>((bits >> (8 * k)) & 0xff);
}

std::uint64_t readLittleEndian(const char* p) {
    std::uint64_t bits = 0;
    for (int k = 0; k < 8; ++k) bits |= std::uint64_t(static_cast<unsigned char>(p[k])) << (8 * k);
    return bits;
}

// True if another connection holds `path` (an SQLite file) locked.
bool tmpIsLocked(const std::string& path) {
    sqlite3* db = nullptr;
    bool locked = false;
    if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) == SQLITE_OK) {
        const int rc = sqlite3_exec(db, "BEGIN IMMEDIATE; ROLLBACK", nullptr, nullptr, nullptr);
        locked = (rc & 0xff) == SQLITE_BUSY || (rc & 0xff) == SQLITE_LOCKED;
    }
    sqlite3_close(db);
    return locked;
}

}  // namespace

std::string encodePositions(const std::vector<Vec2>& positions) {
    std::string out;
    out.reserve(positions.size() * 16);
    for (const auto& p : positions) {
        appendLittleEndian(out, std::bit_cast<std::uint64_t>(p.x));
        appendLittleEndian(out, std::bit_cast<std::uint64_t>(p.y));
    }
    return out;
}

std::vector<Vec2> decodePositions(const std::string& blob, const std::string& where) {
    if (blob.size() % 16 != 0)
        throw InputError(where + ": positions blob of " + std::to_string(blob.size()) +
                         " bytes is not a whole number of (x, y) doubles");
    std::vector<Vec2> out(blob.size() / 16);
    for (std::size_t i = 0; i < out.size(); ++i) {
        out[i].x = std::bit_cast<double>(readLittleEndian(blob.data() + 16 * i));
        out[i].y = std::bit_cast<double>(readLittleEndian(blob.data() + 16 * i + 8));
    }
    return out;
}

std::vector<Vec2> checkedPacking(const std::string& blob, const Scene& scene, const std::vector<Body>& bodies,
                                 const Geometry& box, const std::string& where) {
    const std::vector<Vec2> p = decodePositions(blob, where);
    const double d = scene.d, width = box.width, tol = kPackingTolerance * d;
    auto fail = [&](const std::string& what) {
        throw InputError(where + ": " + what + ": the file is damaged; re-create it with settle");
    };
    if (p.size() != static_cast<std::size_t>(scene.N))
        fail(std::to_string(p.size()) + " disks stored, the scene has N = " + std::to_string(scene.N));
    if (bodies.size() != p.size()) fail("its table bodies does not hold the N = " + std::to_string(scene.N) + " disks");
    auto text = [](auto... values) {
        std::ostringstream s;
        s.precision(17);
        (s << ... << values);
        return s.str();
    };
    auto disk = [&](std::size_t i) { return text("disk ", i, " at (", p[i].x, ", ", p[i].y, ")"); };
    double rMax = box.floorRadius;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double r = bodies[i].radius;
        rMax = std::max(rMax, r);
        if (!std::isfinite(p[i].x) || !std::isfinite(p[i].y)) fail(disk(i) + " is not a finite position");
        if (box.periodic() ? p[i].x < 0.0 || p[i].x >= width || p[i].y < r - tol
                           : p[i].x < r - tol || p[i].x > width - r + tol || p[i].y < r - tol)
            fail(disk(i) + (box.periodic() ? text(" is outside the box (a period of ", width, ", floor at 0, radius ", r, ")")
                                           : text(" is outside the box (walls at 0 and ", width, ", floor at 0, d = ",
                                                  2.0 * r, ")")));
    }
    // Overlaps: a grid of cells of side >= the largest sum of radii (the
    // floor's disks in it too); a disk can only overlap disks in the 3 x 3
    // cells around its own, across the seam between periodic sides.
    const std::size_t n = p.size(), all = n + box.floorDisks.size();
    auto at = [&](std::size_t i) { return i < n ? p[i] : box.floorDisks[i - n]; };
    auto radius = [&](std::size_t i) { return i < n ? bodies[i].radius : box.floorRadius; };
    const int nx = std::max(1, static_cast<int>(width / (2.0 * rMax)));
    const double side = width / nx;
    double top = 0;
    for (std::size_t i = 0; i < all; ++i) top = std::max(top, at(i).y);
    const int ny = static_cast<int>(top / side) + 1;
    std::vector<std::vector<std::size_t>> cell(static_cast<std::size_t>(nx) * ny);
    auto column = [&](Vec2 q) { return std::clamp(static_cast<int>(q.x / side), 0, nx - 1); };
    auto rowOf = [&](Vec2 q) { return std::clamp(static_cast<int>(q.y / side), 0, ny - 1); };
    for (std::size_t i = 0; i < all; ++i) cell[static_cast<std::size_t>(rowOf(at(i))) * nx + column(at(i))].push_back(i);
    for (std::size_t i = 0; i < n; ++i) {
        const int cx = column(p[i]), cy = rowOf(p[i]);
        std::vector<int> columns;
        for (int x = cx - 1; x <= cx + 1; ++x) {
            const int c = box.periodic() ? (x + nx) % nx : x;
            if (c >= 0 && c < nx && std::find(columns.begin(), columns.end(), c) == columns.end()) columns.push_back(c);
        }
        for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, ny - 1); ++y)
            for (int x : columns)
                for (std::size_t j : cell[static_cast<std::size_t>(y) * nx + x]) {
                    if (j == i || (j < n && j < i)) continue;  // each pair of disks once
                    const double sigma = bodies[i].radius + radius(j);
                    const double overlap = sigma - norm(box.separation(p[i], at(j)));
                    if (overlap > tol)
                        fail(disk(i) + " and " + (j < n ? disk(j) : text("the floor's disk ", j - n)) +
                             text(" overlap by ", overlap / d, " d (more than the ", kPackingTolerance, " d allowed)"));
                }
    }
    return p;
}

RunFile::RunFile(const std::string& path) : RunFile(path, path, false) {}

RunFile::RunFile(const std::string& path, const std::string& openPath, bool create)
    : path_(path), openPath_(openPath) {
    if (!create && !fileExists(openPath))
        throw InputError(path + ": no such run file (create it with `settle`)");
    db_ = std::make_unique<Database>(openPath, create ? Database::Mode::Create : Database::Mode::ReadWrite);
    if (create) return;
    exec("PRAGMA synchronous = NORMAL");
    const std::string format = metaValue("format");
    if (format != kRunFormat && format != kMixtureRunFormat)
        throw InputError(path + ": run format \"" + format + "\", this program reads \"" + kRunFormat + "\" and \"" +
                         kMixtureRunFormat + "\"");
    const std::string model = metaValue("model_version");
    if (!knownModel(model))
        throw InputError(path + ": made by model version \"" + model + "\", which this program does not know "
                         "(engine/ModelVersion.h lists " + kModelVersion + " and the past ones): re-create the run with settle");
    scene_ = parseScene(metaValue("scene"), path + " (its stored scene)", model);
    geometry_ = geometryOf(scene_);
    runIndex_ = static_cast<int>(storedInteger("run_index", kMaxRuns - 1));
    seed_ = storedInteger("seed", UINT64_MAX);
    if (seed_ != runSeed(scene_.seed, static_cast<std::uint64_t>(runIndex_)))
        throw InputError(path + ": run key seed = " + std::to_string(seed_) + " is not the seed of run " +
                         std::to_string(runIndex_) + " of its stored scene (" +
                         std::to_string(runSeed(scene_.seed, static_cast<std::uint64_t>(runIndex_))) +
                         "): the file is damaged; re-create it with settle");
    if ((format == kMixtureRunFormat) != (scene_.sizes.kind != SizeKind::Equal))
        throw InputError(path + ": run format \"" + format + "\" does not go with its stored scene (" +
                         kMixtureRunFormat + " is that of a mixture): the file is damaged; re-create it with settle");
    readBodies();
    Statement a(db_->get(), "SELECT value FROM run WHERE key = 'archive'", path_);
    if (a.step()) archive_ = a.text(0);
    // every tap from -1 (the poured packing) to the last, each once
    Statement t(db_->get(), "SELECT count(*), min(tap), max(tap) FROM taps", path_);
    if (t.step() && t.integer(0) > 0 && (t.integer(1) != -1 || t.integer(2) - t.integer(1) + 1 != t.integer(0)))
        throw InputError(path + ": its taps table holds " + std::to_string(t.integer(0)) + " taps from " +
                         std::to_string(t.integer(1)) + " to " + std::to_string(t.integer(2)) +
                         ", not every tap from -1: the file is damaged; re-create it with settle");
    // no snapshot of a tap not done (one query: one read of the file, which
    // a tap changes in one transaction)
    Statement k(db_->get(), "SELECT max(tap), coalesce((SELECT max(tap) FROM taps), 'none') AS last FROM snapshots "
                            "HAVING max(tap) > coalesce((SELECT max(tap) FROM taps), -2)", path_);
    if (k.step())
        throw InputError(path + ": holds a snapshot of tap " + k.text(0) + ", beyond its last tap " + k.text(1) +
                         ": the file is damaged; re-create it with settle");
}

RunFile::~RunFile() = default;
RunFile::RunFile(RunFile&&) noexcept = default;

void RunFile::exec(const std::string& sql) const { db_->exec(sql); }

std::uint64_t RunFile::storedInteger(const std::string& key, std::uint64_t max) const {
    const std::string text = metaValue(key);
    std::uint64_t x = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size() || x > max)
        throw InputError(path_ + ": run key " + key + ": expected a decimal integer in [0, " + std::to_string(max) +
                         "], got \"" + text + "\": the file is damaged; re-create it with settle");
    return x;
}

std::string RunFile::metaValue(const std::string& key) const {
    Statement s(db_->get(), "SELECT value FROM run WHERE key = ?", path_);
    s.bind(1, key);
    if (!s.step()) throw InputError(path_ + ": table run has no key \"" + key + "\" (not a complete run file)");
    return s.text(0);
}

std::string RunFile::modelVersion() const { return metaValue("model_version"); }

RunFile RunFile::create(const std::string& path, const SceneFile& scene, int runIndex, std::uint64_t seed) {
    if (fileExists(path)) throw InputError(path + ": exists already; remove it or choose another name");
    const std::string tmp = path + ".tmp";
    if (fileExists(tmp) && tmpIsLocked(tmp))
        throw InputError(path + ": another settle is creating this run (" + tmp +
                         " is locked); let it finish, or choose another name");
    if (const std::string why = notSimulated(scene.model); !why.empty())
        throw InputError(path + ": not created: " + why);
    std::remove(tmp.c_str());  // left by a settle that was killed
    std::remove((tmp + "-journal").c_str());
    RunFile f(path, tmp, true);
    f.scene_ = scene;
    f.geometry_ = geometryOf(scene);
    f.runIndex_ = runIndex;
    f.seed_ = seed;
    const bool mixture = scene.sizes.kind != SizeKind::Equal;
    try {
        // Held locked until publish(), so that a second settle of the same
        // run cannot take the file for a stale one.
        f.exec("PRAGMA locking_mode = EXCLUSIVE");
        f.exec("PRAGMA synchronous = NORMAL");
        f.exec("BEGIN; " + schema() + (mixture ? kBodiesTable : "") + (scene.framesTap >= -1 ? kFramesTable : ""));
        Statement s(f.db_->get(), "INSERT INTO run (key, value) VALUES (?, ?)", path);
        const std::pair<const char*, std::string> rows[] = {
            {"format", mixture ? kMixtureRunFormat : kRunFormat},
            {"model_version", scene.model},
            {"scene", canonicalJson(scene.simulation)},
            {"run_index", std::to_string(runIndex)},
            {"seed", std::to_string(seed)},
        };
        for (const auto& [k, v] : rows) s.insert(std::string(k), v);
        f.exec("COMMIT");
        f.readBodies();
    } catch (...) {
        f.db_.reset();
        std::remove(tmp.c_str());
        std::remove((tmp + "-journal").c_str());
        throw;
    }
    return f;
}

void RunFile::publish() {
    if (openPath_ == path_) return;
    db_.reset();
    if (std::rename(openPath_.c_str(), path_.c_str()) != 0)
        throw std::runtime_error("cannot rename " + openPath_ + " to " + path_ + ": " + std::strerror(errno));
    openPath_ = path_;
    db_ = std::make_unique<Database>(path_, Database::Mode::ReadWrite);
}

void RunFile::appendTap(const TapRecord& r, const DiskSet& disks) {
    const std::string blob = encodePositions(disks.position);
    const bool mixture = scene_.sizes.kind != SizeKind::Equal;
    exec("BEGIN IMMEDIATE");
    try {
        // The state must still be the tap this one followed: otherwise another
        // process appended taps meanwhile (two `tap`s on one run).
        if (const int last = lastTap(); last != r.tap - 1)
            throw InputError(path_ + ": another process is adding taps to this run (its last tap is now " +
                             std::to_string(last) + ", this process made tap " + std::to_string(r.tap) +
                             "); this one stopped and wrote nothing: let the other finish");
        const bool paths = countsPaths(scene_.model);
        const int columns = kTapColumnCount + (paths ? kPathColumnCount : 0);
        std::string insert = "INSERT INTO taps VALUES (?";
        for (int k = 1; k < columns; ++k) insert += ", ?";
        Statement t(db_->get(), insert + ")", path_);
        const SettleStats& s = r.stats;
        t.bind(1, std::int64_t{r.tap});
        t.bind(2, r.xi);
        const std::int64_t counts[] = {s.events, s.diskCollisions, s.obstacleCollisions, s.wallCollisions,
                                       s.shellExits, s.stalePredictions, s.zenoSlowdowns, s.detachments,
                                       s.stoppedByEnergy, s.stoppedOutright};
        for (int k = 0; k < 10; ++k) t.bind(3 + k, counts[k]);
        t.bind(13, s.maxOverlap / scene_.d);
        t.bind(14, s.duration);
        t.bind(15, r.comHeight);
        if (paths) {
            const std::int64_t pathCounts[kPathColumnCount] = {
                s.netSlowdowns,  s.netStopped,   s.detachedDisks,           s.slowedDisks,
                s.netSlowedDisks, s.zenoRunCosts.studyCollisions, s.zenoRunCosts.netCollisions};
            for (int k = 0; k < kPathColumnCount; ++k) t.bind(16 + k, pathCounts[k]);
        }
        t.step();
        if (scene_.keepsPositionsAt(r.tap)) {
            Statement k(db_->get(), "INSERT INTO snapshots VALUES (?, ?)", path_);
            k.bind(1, std::int64_t{r.tap});
            k.bindBlob(2, blob);
            k.step();
        }
        Statement st(db_->get(), "INSERT OR REPLACE INTO state VALUES (0, ?, ?)", path_);
        st.bind(1, std::int64_t{r.tap});
        st.bindBlob(2, blob);
        st.step();
        if (r.tap == scene_.framesTap) {
            Statement f(db_->get(), "INSERT INTO frames VALUES (?, ?, ?, ?)", path_);
            for (std::size_t k = 0; k < r.frames.time.size(); ++k) {
                f.bind(1, std::int64_t{r.tap});
                f.bind(2, static_cast<std::int64_t>(k));
                f.bind(3, r.frames.time[k]);
                f.bindBlob(4, encodePositions(r.frames.positions[k]));
                f.step();
                f.reset();
            }
        }
        if (mixture && r.tap == -1) {
            Statement b(db_->get(), "INSERT INTO bodies VALUES (?, ?, ?, ?, ?)", path_);
            for (int i = 0; i < disks.size(); ++i) {
                b.bind(1, std::int64_t{i});
                b.bind(2, disks.body[i].radius);
                b.bind(3, disks.body[i].mass);
                b.bind(4, disks.body[i].inertia);
                b.bind(5, std::int64_t{disks.species[i]});
                b.step();
                b.reset();
            }
            bodies_ = disks.body;
            species_ = disks.species;
        }
        Statement tm(db_->get(), "INSERT INTO timings VALUES (?, ?, ?)", path_);
        tm.bind(1, std::int64_t{r.tap});
        tm.bind(2, r.cpuSeconds);
        tm.bind(3, hostName());
        tm.step();
        // An analysis kept in the run file describes the taps it was made of:
        // once the run grows it would be read as the run's, so it goes.
        for (const auto& table : analysisTables()) exec("DROP TABLE " + table);
        exec("COMMIT");
    } catch (...) {
        // SQLite may have rolled back already (a full disk does): then there is
        // nothing to undo, and the original error is the one to tell.
        if (!sqlite3_get_autocommit(db_->get())) sqlite3_exec(db_->get(), "ROLLBACK", nullptr, nullptr, nullptr);
        throw;
    }
}

int RunFile::lastTap() const {
    Statement s(db_->get(), "SELECT tap FROM state WHERE id = 0", path_);
    if (!s.step()) return -2;
    const auto tap = s.integer(0);
    Statement t(db_->get(), "SELECT max(tap) FROM taps", path_);
    t.step();
    if (sqlite3_column_type(t.get(), 0) != SQLITE_INTEGER || t.integer(0) != tap)
        throw InputError(path_ + ": its state is tap " + std::to_string(tap) + " but its taps table ends at " +
                         (sqlite3_column_type(t.get(), 0) == SQLITE_NULL ? std::string("no tap") : t.text(0)) +
                         ": the file is damaged; re-create it with settle");
    return static_cast<int>(tap);
}

DiskSet RunFile::stateDisks() const {
    const int tap = lastTap();
    if (tap == -2) throw InputError(path_ + ": holds no complete tap");
    Statement s(db_->get(), "SELECT positions FROM state WHERE id = 0", path_);
    s.step();
    return DiskSet(checkedPacking(s.text(0), scene_, bodies_, geometry_, path_ + ": state (tap " + std::to_string(tap) + ")"),
                   bodies_, species_);
}

Frames RunFile::frames() const {
    Frames f;
    f.every = scene_.framesEvery;
    if (scene_.framesTap < -1) return f;
    Statement s(db_->get(), "SELECT frame, time, positions FROM frames ORDER BY frame", path_);
    while (s.step()) {
        if (s.integer(0) != static_cast<std::int64_t>(f.time.size()))
            throw InputError(path_ + ": table frames: frame " + s.text(0) + " out of order: the file is damaged; "
                             "re-create it with settle");
        f.time.push_back(s.number(1));
        f.positions.push_back(checkedPacking(s.text(2), scene_, bodies_, geometry_, path_ + ": frame " + s.text(0)));
    }
    return f;
}

Packing RunFile::packing(std::vector<Vec2> positions) const {
    return Packing{std::move(positions), bodies_, species_, geometry_, scene_.d,
                   0.5 * smallestDiameter(scene_), 0.5 * largestDiameter(scene_)};
}

void RunFile::readBodies() {
    if (scene_.sizes.kind == SizeKind::Equal) {
        bodies_ = equalBodies(scene_.N, scene_.d);
        species_.assign(static_cast<std::size_t>(scene_.N), 0);
        return;
    }
    Statement s(db_->get(), "SELECT disk, radius, mass, inertia, species FROM bodies ORDER BY disk", path_);
    const int kinds = scene_.sizes.kind == SizeKind::Species ? static_cast<int>(scene_.sizes.species.size()) : 1;
    const double rMax = 0.5 * largestDiameter(scene_) * (1 + 1e-12);
    bodies_.clear();
    species_.clear();
    while (s.step()) {
        const auto i = static_cast<std::int64_t>(bodies_.size());
        const Body b{s.number(2), s.number(1), s.number(3)};
        const auto k = s.integer(4);
        if (s.integer(0) != i || !(b.radius > 0 && b.radius <= rMax) || !(b.mass > 0 && std::isfinite(b.mass)) ||
            !(b.inertia > 0 && std::isfinite(b.inertia)) || k < 0 || k >= kinds)
            throw InputError(path_ + ": table bodies, disk " + std::to_string(i) +
                             ": expected disks 0, 1, ... with radius in (0, " + formatNumber(rMax) +
                             "], positive mass and moment of inertia and a species of the scene: the file is "
                             "damaged; re-create it with settle");
        bodies_.push_back(b);
        species_.push_back(static_cast<int>(k));
    }
    if (!bodies_.empty() && bodies_.size() != static_cast<std::size_t>(scene_.N))
        throw InputError(path_ + ": table bodies holds " + std::to_string(bodies_.size()) + " disks, the scene has N = " +
                         std::to_string(scene_.N) + ": the file is damaged; re-create it with settle");
}

std::vector<std::string> RunFile::analysisTables() const {
    Statement s(db_->get(), "SELECT name FROM sqlite_master WHERE type = 'table' AND name LIKE 'analysis\\_%' "
                            "ESCAPE '\\' ORDER BY name", path_);
    std::vector<std::string> names;
    while (s.step()) names.push_back(s.text(0));
    return names;
}

std::vector<int> RunFile::keptTaps() const {
    Statement s(db_->get(), "SELECT tap FROM snapshots ORDER BY tap", path_);
    std::vector<int> taps;
    while (s.step()) {
        const auto tap = s.integer(0);
        if (tap < 0 || tap > scene_.taps || !scene_.keepsPositionsAt(static_cast<int>(tap)))
            throw InputError(path_ + ": holds a snapshot of tap " + s.text(0) +
                             ", which its scene's keep_positions does not keep: the file is damaged; re-create it "
                             "with settle");
        taps.push_back(static_cast<int>(tap));
    }
    return taps;
}

std::vector<Vec2> RunFile::snapshot(int tap) const {
    Statement s(db_->get(), "SELECT positions FROM snapshots WHERE tap = ?", path_);
    s.bind(1, std::int64_t{tap});
    if (!s.step())
        throw InputError(path_ + ": no positions kept at tap " + std::to_string(tap) +
                         " (the scene's keep_positions decides which taps are kept)");
    return checkedPacking(s.text(0), scene_, bodies_, geometry_, path_ + ": snapshot of tap " + std::to_string(tap));
}

std::vector<std::pair<std::string, double>> RunFile::stoppingPaths() const {
    std::vector<std::string> columns = {"events", "stopped_by_energy", "stopped_outright", "zeno_slowdowns", "detachments"};
    if (countsPaths(scene_.model))
        for (const char* c : {"net_stopped", "net_slowdowns", "detached_disks", "slowed_disks", "net_slowed_disks",
                              "study_run_collisions", "net_run_collisions"})
            columns.emplace_back(c);
    std::string sql = "SELECT count(*)";
    for (const auto& c : columns) sql += ", avg(" + c + ")";
    Statement s(db_->get(), sql + " FROM taps WHERE tap >= 1", path_);
    std::vector<std::pair<std::string, double>> out;
    if (!s.step() || s.integer(0) == 0) return out;
    for (std::size_t k = 0; k < columns.size(); ++k) out.emplace_back(columns[k], s.number(static_cast<int>(k + 1)));
    return out;
}

std::string RunFile::resultsDigest() const {
    Sha256 h;
    std::vector<std::pair<const char*, const char*>> tables = {
        {"run", "key"}, {"taps", "tap"}, {"snapshots", "tap"}, {"state", "id"}};
    if (scene_.sizes.kind != SizeKind::Equal) tables.push_back({"bodies", "disk"});
    if (scene_.framesTap >= -1) tables.push_back({"frames", "tap, frame"});
    for (const auto& [table, key] : tables) {
        h.update(std::string(table) + '\0');
        Statement s(db_->get(), std::string("SELECT * FROM ") + table + " ORDER BY " + key, path_);
        hashRows(h, s.get());
    }
    return h.hexDigest();
}

}  // namespace tapsim
