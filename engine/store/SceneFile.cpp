#include "SceneFile.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "AtomicFile.h"
#include "JsonReader.h"
#include "System.h"

namespace tapsim {

namespace {

constexpr int kMaxTaps = 10'000'000;
// Memory limits (data/README.md): cells of side d in the insertion box (the
// cell grids of insertion and settling), collision times of the Zeno rule.
constexpr double kMaxCells = 1e7;
constexpr double kMaxCollisionTimes = 1e8;

void readGrains(JsonReader r, Grains& g) {
    g.eps0 = r.number("eps0", 0.0, 1.0);
    g.mu = r.number("mu", 0.0, 100.0);
    g.beta0 = r.number("beta0", -1.0, 1.0);
    g.v0 = r.number("v0", 1e-9, 10.0);
    r.finish();
}

// The stopping keys of the scene's model version. Model 2's two keys of its
// own rule are checked and kept in the scene (its runs are read, not
// simulated, by this engine); the other versions share the study's rule.
// Returns the keys written at their default value.
std::set<std::string> readStopping(JsonReader r, StoppingRules& s, const std::string& model) {
    s.energyTranslational = r.number("energy_translational", 1e-15, 1.0, s.energyTranslational);
    s.energyRotational = r.number("energy_rotational", 1e-15, 1.0, s.energyRotational);
    s.quietCollisions = static_cast<int>(r.integer("quiet_collisions", 1, 1000, s.quietCollisions));
    s.detachMove = r.number("detach_move", 0.0, 0.5, s.detachMove);
    s.maxSlowdowns = static_cast<int>(r.integer("max_slowdowns", 1, 100000, s.maxSlowdowns));
    s.eventBudget = r.integer("event_budget", 1000, 1'000'000'000'000LL, s.eventBudget);
    const char* model2Keys[] = {"zeno_span", "zeno_collisions"};
    const char* studyKeys[] = {"tau_tr", "tau_tr_reading", "tau_tr_factor", "detach_collisions", "net_span",
                               "net_collisions"};
    if (model == kModel2Version) {
        for (const char* k : studyKeys)
            if (r.has(k)) r.fail(k, std::string("is a key of the study's rule, not of ") + kModel2Version);
        r.number("zeno_span", 1e-12, 1.0, 1e-3);
        r.integer("zeno_collisions", 2, 1000, 10);
        r.finish();
        return r.atDefault();
    }
    for (const char* k : model2Keys)
        if (r.has(k))
            r.fail(k, std::string("is a key of ") + kModel2Version + "; under " + model +
                          " the study's rule has tau_tr and the safety net net_span, net_collisions");
    const std::string reading = r.choice("tau_tr_reading", {"fixed", "running_mean"},
                                         s.tauTrReading == TauTrReading::Fixed ? "fixed" : "running_mean");
    s.tauTrReading = reading == "fixed" ? TauTrReading::Fixed : TauTrReading::RunningMean;
    if (s.tauTrReading == TauTrReading::Fixed && r.has("tau_tr_factor"))
        r.fail("tau_tr_factor", "applies to tau_tr_reading \"running_mean\" only");
    if (s.tauTrReading == TauTrReading::RunningMean && r.has("tau_tr"))
        r.fail("tau_tr", "applies to tau_tr_reading \"fixed\" only (running_mean takes tau_tr_factor)");
    s.tauTr = r.number("tau_tr", 1e-12, 1.0, s.tauTr);
    s.tauTrFactor = r.number("tau_tr_factor", 1e-6, 0.5, s.tauTrFactor);
    s.detachCollisions = static_cast<int>(r.integer("detach_collisions", 1, 1000, s.detachCollisions));
    s.netSpan = r.number("net_span", 1e-15, 1.0, s.netSpan);
    s.netCollisions = static_cast<int>(r.integer("net_collisions", 2, 1000, s.netCollisions));
    r.finish();
    return r.atDefault();
}

void readKeep(JsonReader& r, SceneFile& sc) {
    if (!r.has("keep_positions")) return;
    const auto& a = r.array("keep_positions");
    if (a.empty()) sc.defaulted.push_back("/keep_positions");
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].is_number_integer()) {
            const auto t = a[i].get<std::int64_t>();
            if (t < 0 || t > sc.taps)
                r.fail("keep_positions[" + std::to_string(i) + "]",
                       "expected a tap in [0, taps = " + std::to_string(sc.taps) + "], got " + a[i].dump());
            sc.keepPositions.push_back(static_cast<int>(t));
            continue;
        }
        if (!a[i].is_object())
            r.fail("keep_positions[" + std::to_string(i) + "]",
                   "expected a tap (integer) or {\"from\", \"to\", \"step\"}, got " + a[i].dump());
        JsonReader e = r.element("keep_positions", i);
        const auto from = e.integer("from", 0, sc.taps);
        const auto to = e.integer("to", from, sc.taps, sc.taps);  // default: the last tap
        const auto step = e.integer("step", 1, kMaxTaps);
        e.finish();
        if (e.atDefault().count("to")) sc.defaulted.push_back("/keep_positions/" + std::to_string(i) + "/to");
        for (auto t = from; t <= to; t += step) sc.keepPositions.push_back(static_cast<int>(t));
    }
    // (a tap given twice, or the taps in another order, would give the same
    // runs other names)
    for (std::size_t k = 1; k < sc.keepPositions.size(); ++k) {
        const int before = sc.keepPositions[k - 1], tap = sc.keepPositions[k];
        if (tap == before) r.fail("keep_positions", "tap " + std::to_string(tap) + " given twice");
        if (tap < before)
            r.fail("keep_positions", "tap " + std::to_string(tap) + " comes after tap " + std::to_string(before) +
                                         "; list the taps in increasing order");
    }
}

// "species": a list of {d, fraction} (two or more, fractions summing to 1),
// or {distribution, d, dispersity}; sets the nominal d.
void readSpecies(JsonReader& r, SceneFile& sc) {
    Sizes& z = sc.sizes;
    const auto& v = sc.simulation["species"];
    if (v.is_array()) {
        z.kind = SizeKind::Species;
        if (v.size() < 2)
            r.fail("species", "expected two or more {\"d\", \"fraction\"} species (equal disks take the key d)");
        double sum = 0, mean = 0;
        for (std::size_t i = 0; i < v.size(); ++i) {
            JsonReader e = r.element("species", i);
            SpeciesSpec k;
            k.d = e.number("d", 1e-6, 1.0);
            k.fraction = e.number("fraction", 1e-6, 1.0);
            e.finish();
            for (const SpeciesSpec& o : z.species)
                if (o.d == k.d) r.fail("species[" + std::to_string(i) + "]", "diameter " + formatNumber(k.d) + " given twice");
            sum += k.fraction;
            mean += k.fraction * k.d;
            z.species.push_back(k);
        }
        if (std::fabs(sum - 1.0) > 1e-9)
            r.fail("species", "the fractions sum to " + formatNumber(sum) + "; they must sum to 1");
        sc.d = mean;
        return;
    }
    if (!v.is_object())
        r.fail("species", "expected a list of {\"d\", \"fraction\"} or {\"distribution\", \"d\", \"dispersity\"}, got " +
                              v.dump());
    JsonReader e = r.object("species");
    if (!e.has("distribution")) e.fail("distribution", "expected \"uniform\" or \"gaussian\"");
    z.kind = e.choice("distribution", {"uniform", "gaussian"}, "uniform") == "gaussian" ? SizeKind::Gaussian
                                                                                      : SizeKind::Uniform;
    sc.d = e.number("d", 1e-6, 1.0);
    z.dispersity = e.number("dispersity", 1e-4, 0.3);
    e.finish();
}

// The box: width and fill height, and the sides and floor of issue-30 scenes.
void readBox(JsonReader& r, SceneFile& sc) {
    JsonReader b = r.object("box");
    sc.box.width = b.number("width", 1e-6, 1e6);
    sc.fillHeight = b.number("fill_height", 1e-6, 1e6);
    const bool current = sc.model == kModelVersion;
    for (const char* k : {"sides", "floor", "floor_d", "floor_spacing"})
        if (b.has(k) && !current) b.fail(k, "is a key of " + std::string(kModelVersion) + ", not of " + sc.model);
    sc.box.sides = b.choice("sides", {"walls", "periodic"}, "walls") == "periodic" ? Sides::Periodic : Sides::Walls;
    sc.box.roughFloor = b.choice("floor", {"flat", "rough"}, "flat") == "rough";
    if (sc.box.roughFloor) {
        sc.box.floorD = b.number("floor_d", 1e-6, 1.0);
        sc.box.floorSpacing = b.number("floor_spacing", sc.box.floorD, sc.box.width);
        const double n = std::max(1.0, std::round(sc.box.width / sc.box.floorSpacing));
        if (sc.box.width / n < sc.box.floorD)
            b.fail("floor_spacing", "round(width / floor_spacing) = " + formatNumber(n) + " disks of floor_d " +
                                        formatNumber(sc.box.floorD) + " do not fit the width " +
                                        formatNumber(sc.box.width) + "; raise floor_spacing");
    } else {
        for (const char* k : {"floor_d", "floor_spacing"})
            if (b.has(k)) b.fail(k, "applies to \"floor\": \"rough\" only");
    }
    b.finish();
    for (const auto& k : b.atDefault()) sc.defaulted.push_back("/box/" + k);
}

}  // namespace

SceneFile parseScene(const std::string& text, const std::string& where, const std::string& model) {
    SceneFile sc;
    sc.simulation = parseJson(text, where);
    JsonReader r(sc.simulation, where);
    sc.description = r.string("description", "");
    {
        std::vector<std::string> known{kModelVersion};
        for (const PastModel& m : kPastModels) known.emplace_back(m.version);
        sc.model = r.choice("model", known, model);
    }
    readGrains(r.object("grains"), sc.grains);
    sc.N = static_cast<int>(r.integer("N", 1, 1'000'000));
    if (r.has("species")) {
        if (sc.model != kModelVersion)
            r.fail("species", "is a key of " + std::string(kModelVersion) + ", not of " + sc.model);
        if (r.has("d")) r.fail("d", "goes with equal disks; the species give the diameters");
        readSpecies(r, sc);
    } else {
        sc.d = r.number("d", 1e-6, 1.0);
    }
    readBox(r, sc);
    if (r.has("protocol")) {
        if (sc.model != kModelVersion)
            r.fail("protocol", "is a key of " + std::string(kModelVersion) + ", not of " + sc.model);
        r.choice("protocol", {"dilation_kick"}, "dilation_kick");
    }
    if (sc.d >= sc.box.width) r.fail("d", "must be smaller than box.width");
    if (sc.d >= sc.fillHeight) r.fail("d", "must be smaller than box.fill_height");
    const double dMax = largestDiameter(sc);
    if (sc.box.sides == Sides::Periodic && sc.box.width < 4.0 * dMax)
        r.fail("box.width", "periodic sides need a width of at least 4 of the largest diameter (" +
                                formatNumber(4.0 * dMax) + "), so that a disk meets each neighbour only once");
    if (sc.box.roughFloor && sc.fillHeight < sc.box.floorD + 2.0 * dMax)
        r.fail("box.fill_height", "must leave room above the rough floor for two of the largest diameter");
    const double cells = (sc.box.width / sc.d) * (sc.fillHeight / sc.d);
    if (cells > kMaxCells)
        r.fail("box", "box.width / d x box.fill_height / d = " + formatNumber(cells) +
                          " cells of side d, more than the 10^7 the engine's cell grids may take (4 bytes "
                          "each, data/README.md); lower box.width or box.fill_height, or raise d");
    const double floorTop = sc.box.roughFloor ? sc.box.floorD : 0.0;
    const double fraction = sc.N * M_PI * meanSquareDiameter(sc) / 4 / (sc.box.width * (sc.fillHeight - floorTop));
    if (fraction > 0.52)
        r.fail("N", std::string(sc.sizes.kind == SizeKind::Equal ? "N disks of diameter d" : "N disks of the species") +
                        " fill " + std::to_string(fraction) +
                        " of the insertion box; random insertion needs at most 0.52 "
                        "(raise box.fill_height)");
    const auto& steps = r.array("intensity");
    if (steps.empty()) r.fail("intensity", "expected at least one {\"from_tap\", \"xi\"} step");
    sc.taps = static_cast<int>(r.integer("taps", 0, kMaxTaps));
    for (std::size_t i = 0; i < steps.size(); ++i) {
        JsonReader s = r.element("intensity", i);
        IntensityStep st;
        const std::int64_t lo = i == 0 ? 0 : sc.intensity.back().fromTap + 1;
        const std::int64_t hi = i == 0 ? 0 : sc.taps;  // (a step after the last tap would never run)
        st.fromTap = static_cast<int>(s.integer("from_tap", lo, hi));
        st.xi = s.number("xi", 0.0, 1.0);
        s.finish();
        // (a step that changes nothing would give the same runs other names)
        if (i > 0 && st.xi == sc.intensity.back().xi)
            r.fail("intensity[" + std::to_string(i) + "]", "xi " + formatNumber(st.xi) +
                                                              " is the value already in force from tap " +
                                                              std::to_string(sc.intensity.back().fromTap) +
                                                              "; remove this step");
        sc.intensity.push_back(st);
    }
    sc.seed = static_cast<std::uint64_t>(r.integer("seed", 0, (1LL << 53)));
    sc.runs = static_cast<int>(r.integer("runs", 1, kMaxRuns, 1));
    readKeep(r, sc);
    if (r.has("kick")) {
        if (sc.model != kModelVersion)
            r.fail("kick", "is a key of " + std::string(kModelVersion) + ", not of " + sc.model);
        sc.kick = r.choice("kick", {"uniform", "gaussian"}, "uniform") == "gaussian" ? KickDistribution::Gaussian
                                                                                    : KickDistribution::Uniform;
    }
    if (r.has("stopping")) {
        const auto& written = sc.simulation["stopping"];
        const auto atDefault = readStopping(r.object("stopping"), sc.stopping, sc.model);
        for (const auto& k : atDefault) sc.defaulted.push_back("/stopping/" + k);
        if (atDefault.size() == written.size()) sc.defaulted.push_back("/stopping");
    }
    if (static_cast<double>(sc.N) * sc.stopping.netCollisions > kMaxCollisionTimes)
        r.fail("stopping.net_collisions", "N x net_collisions = " + std::to_string(sc.N) + " x " +
                                              std::to_string(sc.stopping.netCollisions) +
                                              " collision times, more than the 10^8 the stopping rules may keep "
                                              "(8 bytes each, data/README.md); lower net_collisions or N");
    if (r.has("analysis")) {
        r.object("analysis");
        sc.analysis = sc.simulation["analysis"];
    }
    r.finish();
    for (const char* key : {"analysis", "runs", "description", "model"}) sc.simulation.erase(key);
    if (r.atDefault().count("kick")) sc.defaulted.push_back("/kick");
    if (r.atDefault().count("protocol")) sc.defaulted.push_back("/protocol");
    return sc;
}

std::string canonicalSimulation(const SceneFile& scene) {
    nlohmann::json j = scene.simulation;
    for (const auto& key : scene.defaulted) {
        const nlohmann::json::json_pointer p(key);
        j[p.parent_pointer()].erase(p.back());
    }
    return canonicalJson(j);
}

SceneFile readScene(const std::string& path, const std::string& model) {
    return parseScene(readJsonText(path), path, model);
}

}  // namespace tapsim
