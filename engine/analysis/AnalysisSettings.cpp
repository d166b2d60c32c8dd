#include "AnalysisSettings.h"

#include <algorithm>
#include <sstream>

#include "Contacts.h"
#include "Errors.h"
#include "JsonReader.h"

namespace tapsim {

const std::vector<std::string>& observableNames() {
    static const std::vector<std::string> names = {"rho", "mobility", "contacts", "pores", "arches", "order"};
    return names;
}

namespace {
std::string allNames() {
    std::string s;
    for (const auto& n : observableNames()) s += (s.empty() ? "" : ", ") + n;
    return s;
}

// Sorts into canonical order; InputError for an unknown or repeated name.
std::vector<std::string> canonicalObservables(const std::vector<std::string>& names, const std::string& where) {
    std::vector<std::string> out;
    for (const auto& n : names) {
        if (std::find(observableNames().begin(), observableNames().end(), n) == observableNames().end())
            throw InputError(where + ": unknown observable \"" + n + "\" (expected some of " + allNames() + ")");
        if (std::find(out.begin(), out.end(), n) != out.end())
            throw InputError(where + ": observable \"" + n + "\" named twice");
        out.push_back(n);
    }
    if (out.empty()) throw InputError(where + ": expected at least one of " + allNames());
    std::vector<std::string> sorted;
    for (const auto& n : observableNames())
        if (std::find(out.begin(), out.end(), n) != out.end()) sorted.push_back(n);
    return sorted;
}
}  // namespace

bool AnalysisSettings::wants(const std::string& observable) const {
    return std::find(observables.begin(), observables.end(), observable) != observables.end();
}

bool AnalysisSettings::needsPositions() const {
    return std::any_of(observables.begin(), observables.end(), [](const std::string& o) { return o != "mobility"; });
}

std::string AnalysisSettings::settingsOf(const std::string& observable) const {
    const nlohmann::json rule = {{"wall_margin", window.wallMargin},
                                   {"floor_margin", window.floorMargin},
                                   {"surface_margin", window.surfaceMargin},
                                   {"surface_column", window.columnWidth}};
    nlohmann::json j = nlohmann::json::object();
    if (observable == "rho") j = {{"window", rule}};
    if (observable == "contacts") j = {{"window", rule}, {"contacts", {{"cutoffs", contactCutoffs}}}};
    if (observable == "pores")
        j = {{"window", rule}, {"pores", {{"tail_from", tailFrom}, {"tail_min_count", tailMinCount}}}};
    if (observable == "arches") j = {{"arches", {{"contact_cutoff", archContactCutoff}}}};
    if (observable == "order")
        j = {{"window", rule}, {"order", {{"cutoff", order.cutoff}, {"ordered_from", order.orderedFrom}}}};
    return canonicalJson(j);
}

AnalysisSettings readAnalysisSettings(const nlohmann::json& analysis, const std::string& where) {
    AnalysisSettings s;
    JsonReader r(analysis, where, "analysis");
    std::vector<std::string> names = observableNames();
    if (r.has("observables")) {
        names.clear();
        for (const auto& v : r.array("observables")) {
            if (!v.is_string()) r.fail("observables", "expected an array of names, got " + v.dump());
            names.push_back(v.get<std::string>());
        }
    }
    s.observables = canonicalObservables(names, where + ": analysis.observables");
    if (r.has("window")) {
        JsonReader w = r.object("window");
        s.window.wallMargin = w.number("wall_margin", 0.0, 1e6, s.window.wallMargin);
        s.window.floorMargin = w.number("floor_margin", 0.0, 1e6, s.window.floorMargin);
        s.window.surfaceMargin = w.number("surface_margin", 0.0, 1e6, s.window.surfaceMargin);
        s.window.columnWidth = w.number("surface_column", 1.0, 1e6, s.window.columnWidth);
        w.finish();
    }
    if (r.has("contacts")) {
        JsonReader c = r.object("contacts");
        if (c.has("cutoffs")) {
            s.contactCutoffs.clear();
            for (const auto& v : c.array("cutoffs")) {
                const double x = v.is_number() ? v.get<double>() : -1.0;
                if (!(x >= 1.0 && x <= kMaxContactCutoff) ||
                    (!s.contactCutoffs.empty() && x <= s.contactCutoffs.back()))
                    c.fail("cutoffs", "expected increasing numbers in [1, 1.15] (in d), got " + v.dump());
                s.contactCutoffs.push_back(x);
            }
            if (s.contactCutoffs.empty()) c.fail("cutoffs", "expected at least one cutoff");
        }
        c.finish();
    }
    if (r.has("pores")) {
        JsonReader p = r.object("pores");
        s.tailFrom = p.number("tail_from", 0.0, 10.0, s.tailFrom);
        s.tailMinCount = static_cast<int>(p.integer("tail_min_count", 2, 1000000, s.tailMinCount));
        p.finish();
    }
    if (r.has("arches")) {
        JsonReader a = r.object("arches");
        s.archContactCutoff = a.number("contact_cutoff", 1.0, kMaxContactCutoff, s.archContactCutoff);
        a.finish();
    }
    if (r.has("order")) {
        JsonReader o = r.object("order");
        s.order.cutoff = o.number("cutoff", 1.0, 1.7, s.order.cutoff);  // below sqrt(3): the first shell only
        s.order.orderedFrom = o.number("ordered_from", 0.0, 1.0, s.order.orderedFrom);
        o.finish();
    }
    r.finish();
    return s;
}

std::vector<std::string> parseObservableList(const std::string& list, const std::string& where) {
    std::vector<std::string> names;
    std::stringstream in(list);
    for (std::string name; std::getline(in, name, ',');) names.push_back(name);
    // (getline drops a trailing empty item: "rho," would read as "rho")
    if (std::find(names.begin(), names.end(), "") != names.end() || (!list.empty() && list.back() == ','))
        throw InputError(where + ": \"" + list + "\" holds an empty item");
    return canonicalObservables(names, where);
}

}  // namespace tapsim
