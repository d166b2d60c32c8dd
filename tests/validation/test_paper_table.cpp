// The validation tier: statements of physics, each with its source, that the
// model as implemented (paper/model.md) must satisfy, on the collision rule
// and on the paper-scale results the figures are drawn from
// (figures/paper/stopping.tsv, equal to what the archive gives: the
// pipeline_paper_figures test).
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "Grains.h"
#include "Random.h"

using namespace tapsim;

namespace {
const double kD = 0.01784;

// The rows of a TSV file with a header line, as maps from column name to text.
std::vector<std::map<std::string, std::string>> readTsv(const std::string& path) {
    std::ifstream in(path);
    REQUIRE_MESSAGE(in.good(), "cannot read " << path);
    auto cells = [](const std::string& line) {
        std::vector<std::string> out;
        std::stringstream s(line);
        for (std::string c; std::getline(s, c, '\t');) out.push_back(c);
        return out;
    };
    std::string line;
    std::getline(in, line);
    auto header = cells(line);
    // the standard errors follow their means, all named "sem": "rho(10) sem", ...
    for (std::size_t k = 1; k < header.size(); ++k)
        if (header[k] == "sem") header[k] = header[k - 1] + " sem";
    std::vector<std::map<std::string, std::string>> rows;
    while (std::getline(in, line)) {
        const auto c = cells(line);
        REQUIRE(c.size() == header.size());
        std::map<std::string, std::string> row;
        for (std::size_t k = 0; k < c.size(); ++k) row[header[k]] = c[k];
        rows.push_back(row);
    }
    return rows;
}

double number(const std::map<std::string, std::string>& row, const std::string& column) {
    REQUIRE_MESSAGE(row.count(column), "no column \"" << column << "\"");
    return std::stod(row.at(column));
}

int disksOf(const std::string& scene) {
    std::ifstream in(std::string(TAPSIM_SOURCE_DIR) + "/data/scenes/" + scene + ".json");
    REQUIRE_MESSAGE(in.good(), "no scene file for " << scene);
    return nlohmann::json::parse(in).at("N").get<int>();
}

const auto kPaperTable = std::string(TAPSIM_SOURCE_DIR) + "/figures/paper/stopping.tsv";
}  // namespace

TEST_CASE("Coulomb's law at every impact: |tangential impulse| <= mu |normal impulse|, equal when sliding "
          "(Walton's rule: O. R. Walton, in Particulate Two-Phase Flow (1993); Herbst, Huthmann & Zippelius, "
          "Granular Matter 2, 211 (2000))") {
    RandomStream rng(11, StreamPurpose::Kick, 0);
    int sliding = 0, sticking = 0;
    for (const Grains& g : {Grains{0.6, 0.4, 0.5, 0.02}, Grains{0.9, 0.2, 0.5, 0.02}}) {
        for (int k = 0; k < 4000; ++k) {
            const double phi = rng.uniform(0, 2 * std::numbers::pi);
            const Vec2 n{std::cos(phi), std::sin(phi)}, t = perp(n);
            Vec2 v{rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)};
            if (dot(n, v) >= 0) v = v - 2 * dot(n, v) * n;
            const double w = rng.uniform(-20, 20);
            const Body b = Body::homogeneous(1, kD / 2);  // m = 1: impulses are velocity changes
            const Kick c = collideWithImmovable(g, n, v, w, b);
            const double jn = std::fabs(dot(n, c.dv1)), jt = std::fabs(dot(t, c.dv1));
            const Vec2 vr = v - b.radius * w * t;
            const double eps = restitution(g, -dot(n, v));
            // M / M_t of a disk against an immovable body: 1 + m R^2 / I = 1 + 1/q
            const double massRatio = 1 + b.mass * b.radius * b.radius / b.inertia;
            const bool slides = tangentialRestitution(g, eps, dot(n, vr), dot(t, vr), massRatio) < g.beta0;
            CHECK(jt <= g.mu * jn * (1 + 1e-12) + 1e-15);
            if (slides) {
                ++sliding;
                CHECK(jt == doctest::Approx(g.mu * jn).epsilon(1e-12));
            } else {
                ++sticking;
            }
        }
    }
    CHECK(sliding > 100);  // both regimes were sampled
    CHECK(sticking > 100);
}

TEST_CASE("restitution power laws: 1 - eps ~ v^(1/5) for slow impacts (viscoelastic: Brilliantov, Spahn, "
          "Hertzsch & Poeschel, Phys. Rev. E 53, 5382 (1996)), eps ~ v^(-1/4) for fast ones (plastic: "
          "Thornton & Ning, Powder Technol. 99, 154 (1998)); Eq. 5 of the study") {
    const Grains g{0.6, 0.4, 0.5, 0.02};
    for (double v : {1e-3, 4e-3, 0.01}) {
        // speeds 32 times smaller: 1 - eps 32^(1/5) = 2 times smaller
        CHECK((1 - restitution(g, v)) / (1 - restitution(g, v / 32)) == doctest::Approx(2.0).epsilon(1e-12));
    }
    for (double v : {0.03, 0.1, 1.0}) {
        // speeds 16 times larger: eps 16^(1/4) = 2 times smaller
        CHECK(restitution(g, v) / restitution(g, 16 * v) == doctest::Approx(2.0).epsilon(1e-12));
    }
}

TEST_CASE("paper scale: fewer than about 1 % of the disks stopped outright per tap (the study, "
          "Arsenovic et al., Phys. Rev. E 74, 061302 (2006), Sec. II)") {
    const auto rows = readTsv(kPaperTable);
    REQUIRE(rows.size() >= 10);
    for (const auto& row : rows) {
        CAPTURE(row.at("scene"));
        double outright = number(row, "stopped outright per tap");
        const double net = number(row, "net stops per tap");  // NaN: model 2 has no net
        if (!std::isnan(net)) outright += net;
        CHECK(outright < 0.01 * disksOf(row.at("scene")));
    }
}

TEST_CASE("paper scale: no packing denser than the hexagonal one, pi / (2 sqrt 3) (Thue 1910; Fejes Toth 1940), "
          "and tapping compacts: rho at the last tap above rho at tap 10 (Knight, Fandrich, Lau, Jaeger & Nagel, "
          "Phys. Rev. E 51, 3957 (1995); the study, Fig. 1)") {
    const double hexagonal = std::numbers::pi / (2 * std::sqrt(3.0));
    for (const auto& row : readTsv(kPaperTable)) {
        CAPTURE(row.at("scene"));
        const double rho10 = number(row, "rho(10)"), rhoLast = number(row, "rho(last tap)");
        CHECK(rhoLast < hexagonal);
        CHECK(rho10 < hexagonal);
        // beyond three combined standard errors of the two means
        CHECK(rhoLast - rho10 > 3 * std::hypot(number(row, "rho(10) sem"), number(row, "rho(last tap) sem")));
    }
}
