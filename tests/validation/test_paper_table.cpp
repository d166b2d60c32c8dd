// Statements of physics, each with its source, on the committed paper-scale
// results the figures are drawn from (figures/paper/stopping.tsv, equal to
// what the archive gives: the pipeline_paper_figures test). They read a table
// and simulate nothing, so they are in the pipeline tier (the validation
// tier, tests/validation/test_physics.cpp, runs the engine).
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {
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
