// The checks of the results themselves: the drift of rho over the steady
// state (has a scene settled?) and the coverage of quoted errors (do they
// mean what they claim?), on synthetic data of known answer.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "Coverage.h"
#include "Drift.h"
#include "Noise.h"

using namespace tapsim;

namespace {
// `runs` series rho(t) = a + slope t + noise(sigma) at t = 0..taps.
std::vector<std::vector<Sample>> lines(int runs, int taps, double slope, double sigma, unsigned long seed) {
    Noise noise(seed);
    std::vector<std::vector<Sample>> out(runs);
    for (auto& r : out)
        for (int t = 0; t <= taps; ++t) r.push_back({t, 0.85 + slope * t + noise(sigma)});
    return out;
}
}  // namespace

TEST_CASE("the steady state is the last fifth of the taps") {
    CHECK(steadyState(500).first == 400);
    CHECK(steadyState(500).last == 500);
    CHECK(steadyState(1000).first == 800);
    CHECK(steadyState(7).first == 5);  // 28 / 5 rounded down
}

TEST_CASE("drift: a known slope is recovered within its error, and only the window counts") {
    const double slope = 2e-5;  // 0.002 per 100 taps, the size of the creep at 3 %
    auto runs = lines(16, 500, slope, 2e-3, 11);
    // Taps before the window follow another law; they must not count.
    for (auto& r : runs)
        for (auto& s : r)
            if (s.tap < 400) s.value = 0.7;
    const Drift d = driftOver(runs, steadyState(500));
    CHECK(d.runs == 16);
    // Each run's slope over 101 taps has sd sigma sqrt(12 / 101^3) ~ 6.8e-6; the mean of 16: 1.7e-6.
    CHECK(d.error == doctest::Approx(2e-3 * std::sqrt(12.0 / (101.0 * 101 * 101)) / 4).epsilon(0.35));
    CHECK(std::abs(d.slope - slope) < 3 * d.error);
    CHECK(d.significant());
}

TEST_CASE("drift: a settled scene has a slope consistent with zero") {
    int significant = 0;
    for (unsigned long seed = 1; seed <= 50; ++seed)
        if (driftOver(lines(8, 500, 0.0, 2e-3, seed), steadyState(500)).significant()) ++significant;
    // 2 sigma with 8 runs (t distribution, 7 dof): about 8 % of settled scenes are flagged.
    CHECK(significant <= 9);
    CHECK(significant >= 1);
}

TEST_CASE("drift: one run has no error; too few taps or no runs are refused") {
    const Drift one = driftOver(lines(1, 100, 1e-4, 1e-3, 3), steadyState(100));
    CHECK(std::isnan(one.error));
    CHECK_FALSE(one.significant());
    CHECK_THROWS_AS(driftOver(lines(2, 100, 0, 1e-3, 3), {99, 100}), std::invalid_argument);
    CHECK_THROWS_AS(driftOver({}, steadyState(100)), std::invalid_argument);
}

TEST_CASE("coverage: honest errors cover 68 %, errors half as large about 38 %") {
    Noise noise(5);
    std::vector<SetFit> honest, tooSmall;
    for (int k = 0; k < 4000; ++k) {
        const double v = 1.0 + noise(0.1);
        honest.push_back({v, 0.1});
        tooSmall.push_back({v, 0.05});
    }
    const Coverage c = coverageOf(honest, 1.0);
    CHECK(c.sets == 4000);
    CHECK(c.spread == doctest::Approx(0.1).epsilon(0.05));
    CHECK(c.spreadError == doctest::Approx(0.1 / std::sqrt(2.0 * 3999)).epsilon(0.05));
    CHECK(c.meanQuoted == doctest::Approx(0.1));
    CHECK(c.coverage == doctest::Approx(0.6827).epsilon(0.04));  // binomial sd 0.007
    CHECK(coverageOf(tooSmall, 1.0).coverage == doctest::Approx(0.3829).epsilon(0.06));
    CHECK_THROWS_AS(coverageOf({{1.0, 0.1}}, 1.0), std::invalid_argument);
}

TEST_CASE("coverage: sets without a quoted error count in the spread, not in the coverage") {
    const double none = std::nan("");
    const Coverage c = coverageOf({{1.0, 0.5}, {2.0, none}, {3.0, 0.1}}, 2.0);
    CHECK(c.sets == 3);
    CHECK(c.spread == doctest::Approx(1.0));
    CHECK(c.quoted == 2);
    CHECK(c.meanQuoted == doctest::Approx(0.3));
    CHECK(c.coverage == doctest::Approx(0.0));  // |1 - 2| > 0.5, |3 - 2| > 0.1
    const Coverage fixed = coverageOf({{1.0, none}, {1.0, none}}, 1.0);
    CHECK(fixed.quoted == 0);
    CHECK(std::isnan(fixed.coverage));
    CHECK(fixed.spread == 0.0);
}

namespace {
// `runs` series of a fast exponential rise on a slow creep:
// rho(t) = 0.80 + 0.06 (1 - exp(-t/10)) + creep t + noise(sigma), t = 0..taps.
std::vector<std::vector<Sample>> riseAndCreep(int runs, int taps, double creep, double sigma, unsigned long seed) {
    Noise noise(seed);
    std::vector<std::vector<Sample>> out(runs);
    for (auto& r : out)
        for (int t = 0; t <= taps; ++t) r.push_back({t, 0.80 + 0.06 * (1 - std::exp(-t / 10.0)) + creep * t + noise(sigma)});
    return out;
}
}  // namespace

TEST_CASE("plateau: the fast rise ends where its deficit from the creep line is 5 % of its start") {
    // Noiseless: the creep line over taps 250..500 is 0.86 + 2e-5 t, the
    // deficit 0.06 exp(-t/10); smoothed over t-2..t+2 it is 1.0100 times that
    // inside, and its start (taps 0..2) 0.06 x 0.9056: the smoothed deficit is
    // 5 % of its start once exp(-t/10) <= 0.04483, first at t = 32.
    const Plateau p = plateauOf(riseAndCreep(1, 500, 2e-5, 0.0, 1), 500);
    CHECK(p.creep.first == 250);
    CHECK(p.tap == 32);
    CHECK(p.level == doctest::Approx(0.86 + 2e-5 * 32).epsilon(1e-6));
    CHECK(p.slope == doctest::Approx(2e-5).epsilon(1e-6));
    CHECK(std::isnan(p.levelError));  // one run
    // The last fifth's mean lies above the plateau by the creep over taps 32..450.
    double last = 0;
    for (int t = 400; t <= 500; ++t) last += (0.86 + 2e-5 * t) / 101;
    CHECK(last - p.level == doctest::Approx(2e-5 * 418).epsilon(1e-3));
}

TEST_CASE("plateau: eight noisy runs, the level within its error; a flat curve is refused") {
    const Plateau p = plateauOf(riseAndCreep(8, 500, 1e-5, 3e-3, 7), 500);
    CHECK(p.tap >= 28);
    CHECK(p.tap <= 36);
    REQUIRE(p.levelError > 0);
    CHECK(std::fabs(p.level - (0.86 + 1e-5 * p.tap)) <= 3 * p.levelError);
    CHECK(std::fabs(p.slope - 1e-5) <= 3 * p.slopeError);
    CHECK_THROWS_AS(plateauOf(lines(4, 200, 0.0, 0.0, 1), 200), std::invalid_argument);
    CHECK_THROWS_AS(plateauOf({}, 200), std::invalid_argument);
}
