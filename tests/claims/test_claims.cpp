// The claims table's rules on inputs of known answer: a claim holds, fails or
// holds in part as its numbers say, a budget choice that turns a part is
// named, a missing measurement leaves the claim untested with its reason.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "ClaimFiles.h"
#include "Claims.h"
#include "Errors.h"

using namespace tapsim;

namespace {

// Scenes of grains A and B at 0.5, 1, 3, 5 % whose numbers follow the study's
// claims (tau and rho_inf fall with xi, alpha rises, B denser), errors small.
ClaimInputs studyLike() {
    ClaimInputs in;
    for (const std::string g : {"A", "B"})
        for (double xi : {0.5, 1.0, 3.0, 5.0}) {
            SceneResult s;
            s.name = g + "-xi" + std::to_string(xi);
            s.grains = g;
            s.xi = xi;
            s.disks = 1000;
            s.converged = s.stretchedConverged = true;
            const double b = g == "B" ? 1.0 : 0.0;
            s.tau = {40.0 * std::pow(xi, -0.8) / (1 + b), 0.5};
            s.stretchedTau = {1.2 * s.tau.value, 0.5};
            s.alpha = {0.6 + 0.15 * std::sqrt(xi) - 0.1 * b, 0.01};
            s.rhoInf = {0.90 - (0.004 - 0.002 * b) * xi + 0.005 * b, 0.0005};
            s.rho0 = {0.78 + 0.03 * b, 0.002};
            s.lastFifth = s.rhoInf;
            s.chi2PerDof = 1.1;
            s.stretchedChi2PerDof = 1.2;
            in.scenes.push_back(s);
        }
    in.power["A"] = {true, {40.0, 1.0}, {1.6, 0.05}, 1.0};
    in.power["B"] = {true, {20.0, 1.0}, {1.6, 0.05}, 1.0};
    return in;
}

const ClaimRow& row(const std::vector<ClaimRow>& rows, const std::string& id) {
    for (const auto& r : rows)
        if (r.id == id) return r;
    FAIL("no row " << id);
    return rows.front();
}

}  // namespace

TEST_CASE("claims: eighteen rows, in order, each with a verdict") {
    const auto rows = evaluateClaims(studyLike());
    REQUIRE(rows.size() == 18);
    for (int k = 0; k < 18; ++k) {
        CAPTURE(k);
        CHECK(rows[k].id == "C" + std::to_string(k + 1));
        CHECK(!rows[k].verdict.empty());
    }
}

TEST_CASE("claims: the density laws hold on study-like numbers, and fail when the numbers say otherwise") {
    ClaimInputs in = studyLike();
    auto rows = evaluateClaims(in);
    CHECK(row(rows, "C1").verdict == "holds");
    CHECK(row(rows, "C2").verdict == "holds");
    CHECK(row(rows, "C3").verdict == "holds");
    CHECK(row(rows, "C4").verdict == "holds");
    CHECK(row(rows, "C5").verdict == "holds");
    CHECK(row(rows, "C6").verdict == "holds");
    CHECK(row(rows, "C17").verdict == "holds");

    // B's first packings no denser than A's: C17 fails; one bad fit: C1 holds in part
    for (auto& s : in.scenes) s.rho0 = {0.78, 0.002};
    in.scenes[0].chi2PerDof = 5.0;
    rows = evaluateClaims(in);
    CHECK(row(rows, "C17").verdict == "does not hold");
    CHECK(row(rows, "C1").verdict == "does not hold");  // (one part, over all scenes)
    CHECK(row(rows, "C1").numbers.find("not fitting: A 0.5 %") != std::string::npos);

    // gamma of B apart from A's: C4 holds in part, its part (b) named
    in = studyLike();
    in.power["B"].gamma = {2.4, 0.05};
    CHECK(row(evaluateClaims(in), "C4").verdict == "holds in part (not (b))");
}

TEST_CASE("claims: a budget choice that turns a part is named, with the range of the numbers") {
    ClaimInputs in = studyLike();
    // a choice that lowers gamma of A below 0 turns C3's part (a); one that moves it a little turns nothing
    in.budget.push_back({"gamma (grains A)", "fit from tap 15 (5)", "fit", -1.7, 0.1, 0.05});
    in.budget.push_back({"gamma (grains A)", "surface margin 2 d (4 d)", "analysis", 0.1, 0.01, 0.05});
    const auto rows = evaluateClaims(in);
    const auto& c3 = row(rows, "C3");
    CHECK(c3.verdict == "holds; under the budget's choices: (a) fails under fit from tap 15 (5)");
    CHECK(c3.choices.find("gamma (grains A) -0.1 .. 1.7") != std::string::npos);
}

TEST_CASE("claims: P(v)'s peaks are found where the bins say, and a missing measurement is untested") {
    ClaimInputs in = studyLike();
    // a histogram with a sharp peak at the hexagonal value and none at the square one
    Block h;
    h.name = "fig7/3.tsv";
    for (int k = 0; k < 60; ++k) {
        const double lo = 0.005 * k;
        const double hex = std::sqrt(3.0) / M_PI - 0.5;
        h.columns["v_lo"].push_back(lo);
        h.columns["count"].push_back((hex >= lo && hex < lo + 0.005) ? 50.0 : 10.0);
        h.columns["count_sem"].push_back(1.0);
    }
    in.blocks["fig7/3.tsv"] = h;
    Block v0;
    v0.name = "fig7/v0.tsv";
    v0.columns["xi"] = {0.03};
    v0.columns["v0_pore (v_d)"] = {0.15};
    v0.columns["v0_pore_error (v_d)"] = {0.01};
    in.blocks["fig7/v0.tsv"] = v0;
    // (one intensity: the rule needs two)
    CHECK(row(evaluateClaims(in), "C11").verdict.rfind("not tested", 0) == 0);
    v0.columns["xi"] = {0.01, 0.03};
    v0.columns["v0_pore (v_d)"] = {0.30, 0.15};
    v0.columns["v0_pore_error (v_d)"] = {0.01, 0.01};
    in.blocks["fig7/v0.tsv"] = v0;
    Block h1 = h;
    in.blocks["fig7/1.tsv"] = h1;
    const auto rows = evaluateClaims(in);
    const auto& c11 = row(rows, "C11");
    CHECK(c11.numbers.find("no peak: square at 1 %, square at 3 %") != std::string::npos);
    CHECK(c11.numbers.find("hexagonal at") == std::string::npos);
    CHECK(row(evaluateClaims(in), "C10").verdict.rfind("not tested: ", 0) == 0);
}

TEST_CASE("claims: a figure's data file reads as its named blocks; a ragged row names the file and line") {
    const std::string path = "claims_blocks_test.tsv";
    {
        std::ofstream f(path);
        f << "# memory/b.states.tsv\nstate\ttap\trho\nA1\t30\t0.8268\nA2\t20\t0.8270\n\n\n"
             "# fig4/1.02.tsv\ntap\tmean_coordination\tmean_coordination_sem\trows\n0\t3.32\t0.005\t80\n1\t3.37\t0.005\t80\n";
    }
    const auto blocks = readBlocks(path, "");
    REQUIRE(blocks.size() == 2);
    const Block& states = blocks.at("memory/b.states.tsv");
    CHECK(states.text("state") == std::vector<std::string>{"A1", "A2"});
    CHECK(states.column("tap") == std::vector<double>{30, 20});
    CHECK(std::isnan(states.column("state")[0]));
    CHECK(blocks.at("fig4/1.02.tsv").column("mean_coordination_sem")[1] == 0.005);
    CHECK_THROWS_WITH_AS(states.column("rows"), doctest::Contains("has no column rows"), InputError);
    {
        std::ofstream f(path);
        f << "tap\tn1\n0\t0.1\n1\n";
    }
    CHECK_THROWS_WITH_AS(readBlocks(path, "fig5"), doctest::Contains("claims_blocks_test.tsv, line 3"), InputError);
    std::remove(path.c_str());
}

TEST_CASE("claims: C10 from the arches' persistence, lowest against highest intensity") {
    ClaimInputs in = studyLike();
    CHECK(row(evaluateClaims(in), "C10").verdict.rfind("not tested: ", 0) == 0);
    // an arch at 0.1 % survives 90 % of taps (lifetime 10 taps), at 3 % a third (1.5 taps)
    in.arches = {{0.1, 8, {0.9, 0.02}, {0.85, 0.02}}, {1, 8, {0.6, 0.03}, {0.6, 0.03}}, {3, 8, {1.0 / 3, 0.03}, {0.4, 0.03}}};
    const ClaimRow held = row(evaluateClaims(in), "C10");
    CHECK(held.verdict == "holds");
    CHECK(held.numbers.find("0.1 %: s = 0.9") != std::string::npos);
    CHECK(held.numbers.find("(lifetime 10 taps)") != std::string::npos);
    // the same persistence everywhere, within the errors: does not hold
    in.arches = {{0.1, 8, {0.5, 0.05}, {0.5, 0.05}}, {3, 8, {0.45, 0.05}, {0.48, 0.05}}};
    CHECK(row(evaluateClaims(in), "C10").verdict == "does not hold");
    // one intensity only: untested
    in.arches.resize(1);
    CHECK(row(evaluateClaims(in), "C10").verdict.rfind("not tested: ", 0) == 0);
}
