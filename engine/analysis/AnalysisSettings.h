// Settings of the `analyse` stage: the scene's optional "analysis" object
// (keys, ranges and defaults in data/README.md, "Observables (analyse)").
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "Order.h"
#include "Window.h"

namespace tapsim {

// The observables in their canonical order; each names the tables it owns.
const std::vector<std::string>& observableNames();

struct AnalysisSettings {
    std::vector<std::string> observables;  // a subset of observableNames(), canonical order
    WindowRule window;                     // margins and column width in d
    std::vector<double> contactCutoffs = {1.02, 1.04, 1.06};  // d_c / d, ascending
    double tailFrom = 0.25;  // v0_pore from the free volumes v >= tailFrom
    int tailMinCount = 20;   // fewer tail triangles: no v0_pore
    double archContactCutoff = 1.02;  // d
    OrderRule order;                  // six-fold order: neighbour cutoff and ordered threshold

    bool wants(const std::string& observable) const;
    // Some observable is computed from the kept positions (all but mobility).
    bool needsPositions() const;
    // The settings an observable depends on, as canonical JSON text (stored
    // in analysis_settings beside its tables).
    std::string settingsOf(const std::string& observable) const;
};

// Reads the "analysis" object (an empty object gives the defaults); `where`
// names the scene file. InputError naming the key, range and value found.
AnalysisSettings readAnalysisSettings(const nlohmann::json& analysis, const std::string& where);

// A comma-separated list of observables (the --observables option), in
// canonical order. InputError naming `where` for an unknown or empty name.
std::vector<std::string> parseObservableList(const std::string& list, const std::string& where);

}  // namespace tapsim
