// The fit version's guard: every law fitted to fixed, seeded noisy data, its
// numbers against tests/data/golden-fits.json, which names the fit version
// (fit/VERSION) they were made by.
//
//   golden_fit check FILE   exit 0 when FILE is of this fit version and every
//                           number agrees to 1e-9 (relative); else 1, saying
//                           which number moved and what to do
//   golden_fit write FILE   writes this build's numbers (write-then-rename)
//
// A change that moves a fit's numbers must bump fit/VERSION (cached fits and
// stored budget results are named by it) and then write the file anew.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "AtomicFile.h"
#include "JsonReader.h"
#include "Laws.h"
#include "MittagLeffler.h"
#include "Noise.h"

using namespace tapsim;

namespace {

// Noisy data of each law (8 runs where the law is fitted to runs), with the options it needs.
struct Case {
    std::string name, law;
    std::vector<DataPoint> points;
    FitOptions options;
};

std::vector<Case> cases() {
    Noise noise(2026);
    std::vector<Case> all;
    auto relaxation = [&](const std::string& law, Level rho0, Level rhoInf) {
        Case c{law + " rho_0 " + (rho0 == Level::measured ? "measured" : "fitted") + " rho_inf " +
                   (rhoInf == Level::measured ? "measured" : "fitted"),
               law, {}, {}};
        const MittagLeffler e(0.75);
        for (int run = 0; run < 8; ++run)
            for (int t = 0; t <= 300; ++t) {
                const double u = std::pow(t / 25.0, 0.75);
                const double k = law == "stretched" ? std::exp(-u) : e(-u);
                c.points.push_back({std::to_string(run), double(t), 0.86 - 0.07 * k + noise(2e-3), {}});
            }
        c.options.xMin = kTransientFrom;
        c.options.rho0 = rho0;
        c.options.rhoInf = rhoInf;
        c.options.bootstrapReplicas = 20;
        return c;
    };
    all.push_back(relaxation("mittag-leffler", Level::measured, Level::fitted));
    all.push_back(relaxation("mittag-leffler", Level::fitted, Level::fitted));
    all.push_back(relaxation("mittag-leffler", Level::measured, Level::measured));
    all.push_back(relaxation("stretched", Level::measured, Level::fitted));
    Case power{"power", "power", {}, {}};
    for (double xi : {0.1, 0.5, 0.7, 1.0, 2.0, 3.0, 5.0}) {
        const double tau = 40.0 * std::pow(xi, -0.85);
        power.points.push_back({"", xi, tau * (1.0 + noise(0.05)), 0.05 * tau});
    }
    all.push_back(power);
    Case mobility{"mobility", "mobility", {}, {}};
    const MittagLeffler e0(0.8, 0.0);
    for (int run = 0; run < 8; ++run)
        for (int t = 1; t <= 300; ++t)
            mobility.points.push_back(
                {std::to_string(run), double(t), -(1.0 / 1.2) / t * e0(-std::pow(t / 20.0, 0.8)) + noise(1e-3), {}});
    mobility.options.xMin = kTransientFrom;
    mobility.options.tau = 20.0;
    mobility.options.alpha = 0.8;
    mobility.options.bootstrapReplicas = 20;
    all.push_back(mobility);
    Case density{"mobility-density", "mobility-density", {}, {}};
    for (double rt = 0.3; rt < 0.99; rt += 0.01)
        density.points.push_back({"", rt, 0.02 * std::pow(1.0 - rt, 2.4) * std::exp(noise(0.03)), {}});
    all.push_back(density);
    Case tail{"tail", "tail", {}, {}};
    for (double v = 0.0; v < 2.0; v += 0.02)
        tail.points.push_back({"", v, (v < 0.1 ? v / 0.1 : std::exp(-(v - 0.1) / 0.15)) * std::exp(noise(0.02)), {}});
    all.push_back(tail);
    return all;
}

nlohmann::json numbers() {
    nlohmann::json j = {{"fit_version", kFitVersion}, {"fits", nlohmann::json::object()}};
    for (const auto& c : cases()) {
        const FitReport r = fitLaw(c.law, c.points, c.options);
        nlohmann::json f = {{"converged", r.converged}, {"chi2", r.chi2}};
        for (const auto& p : r.parameters) {
            f[p.name + ".value"] = p.value;
            if (!p.fixed || p.measured) f[p.name + ".error"] = p.error;
            if (p.bootstrapError) f[p.name + ".bootstrap_error"] = *p.bootstrapError;
        }
        j["fits"][c.name] = f;
    }
    return j;
}

int check(const std::string& file) {
    const auto golden = readJsonFile(file);
    const auto now = numbers();
    if (golden.value("fit_version", "") != kFitVersion) {
        std::fprintf(stderr,
                     "golden_fit: %s holds the numbers of fit version %s, this build is %s (fit/VERSION): once the "
                     "new numbers are intended, write them: golden_fit write %s\n",
                     file.c_str(), golden.value("fit_version", "?").c_str(), kFitVersion, file.c_str());
        return 1;
    }
    int moved = 0;
    for (const auto& [name, f] : now["fits"].items())
        for (const auto& [key, value] : f.items()) {
            const auto& g = golden["fits"].contains(name) ? golden["fits"][name] : nlohmann::json::object();
            const bool same = g.contains(key) && (value.is_boolean() ? g[key] == value
                                                                      : std::fabs(g[key].get<double>() - value.get<double>()) <=
                                                                            1e-9 * std::fabs(value.get<double>()));
            if (same) continue;
            ++moved;
            std::fprintf(stderr, "golden_fit: %s, %s: %s, the golden file %s\n", name.c_str(), key.c_str(),
                         value.dump().c_str(), g.contains(key) ? g[key].dump().c_str() : "has none");
        }
    if (moved)
        std::fprintf(stderr,
                     "golden_fit: %d numbers moved under fit version %s: bump fit/VERSION (it names the cached "
                     "fits and budget results), then golden_fit write %s\n",
                     moved, kFitVersion, file.c_str());
    return moved ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string mode = argc == 3 ? argv[1] : "";
    if (mode == "write") {
        writeFileAtomically(argv[2], numbers().dump(2) + "\n");
        return 0;
    }
    if (mode == "check") return check(argv[2]);
    std::fprintf(stderr, "usage: golden_fit check|write FILE.json\n");
    return 2;
}
