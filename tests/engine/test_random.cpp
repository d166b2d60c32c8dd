// Seeded streams: reproducible, independent per (seed, purpose, index), uniform.
#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>
#include <vector>

#include "Random.h"

using namespace tapsim;

TEST_CASE("a stream is a pure function of (seed, purpose, index)") {
    RandomStream a(7, StreamPurpose::Kick, 12), b(7, StreamPurpose::Kick, 12);
    for (int k = 0; k < 1000; ++k) REQUIRE(a.next() == b.next());
    RandomStream c(7, StreamPurpose::Kick, 13), d(7, StreamPurpose::Insertion, 12), e(8, StreamPurpose::Kick, 12);
    RandomStream f(7, StreamPurpose::Kick, 12);
    const auto x = f.next();
    CHECK(c.next() != x);
    CHECK(d.next() != x);
    CHECK(e.next() != x);
    CHECK(runSeed(1, 0) != runSeed(1, 1));
    CHECK(runSeed(1, 0) != runSeed(2, 0));
}

TEST_CASE("uniform numbers: in range, flat (chi-square over 50 bins), mean and variance") {
    RandomStream r(2024, StreamPurpose::Kick, 0);
    const int n = 500000, bins = 50;
    std::vector<int> count(bins, 0);
    double sum = 0, sum2 = 0;
    for (int k = 0; k < n; ++k) {
        const double u = r.uniform();
        REQUIRE(u >= 0.0);
        REQUIRE(u < 1.0);
        ++count[static_cast<int>(u * bins)];
        sum += u;
        sum2 += u * u;
    }
    double chi2 = 0;
    for (int c : count) chi2 += (c - n / bins) * (c - n / bins) / double(n / bins);
    CHECK(chi2 < 90);  // 49 degrees of freedom: p ~ 5e-4 to exceed
    CHECK(sum / n == doctest::Approx(0.5).epsilon(0.005));
    CHECK(sum2 / n - (sum / n) * (sum / n) == doctest::Approx(1.0 / 12).epsilon(0.01));
    for (int k = 0; k < 1000; ++k) {
        const double v = r.uniform(-2.0, 3.0);
        REQUIRE(v >= -2.0);
        REQUIRE(v < 3.0);
    }
}
