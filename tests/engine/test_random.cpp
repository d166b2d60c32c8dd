// Seeded streams: reproducible, independent per (seed, purpose, index), uniform.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "Random.h"

using namespace tapsim;

TEST_CASE("known answers: SplitMix64 and xoshiro256** give the reference implementations' outputs") {
    // SplitMix64 (Vigna, prng.di.unimi.it/splitmix64.c): the generator with
    // state x returns splitMix64(x) and advances x by 0x9E3779B97F4A7C15. The
    // published first outputs for the seed 1234567 (also Rosetta Code,
    // "Pseudo-random numbers/Splitmix64") and for the seed 0:
    const std::uint64_t golden = 0x9E3779B97F4A7C15ull;
    const std::uint64_t from1234567[] = {6457827717110365317ull, 3203168211198807973ull, 9817491932198370423ull,
                                         4593380528125082431ull, 16408922859458223821ull};
    for (std::uint64_t k = 0; k < 5; ++k) CHECK(splitMix64(1234567 + k * golden) == from1234567[k]);
    const std::uint64_t from0[] = {0xE220A8397B1DCDAFull, 0x6E789E6AA1B965F4ull, 0x06C45D188009454Full};
    for (std::uint64_t k = 0; k < 3; ++k) CHECK(splitMix64(k * golden) == from0[k]);
    // xoshiro256** 1.0 (Blackman & Vigna 2018, prng.di.unimi.it/xoshiro256starstar.c)
    // from the state {1, 2, 3, 4}: the reference outputs.
    auto r = RandomStream::fromState(1, 2, 3, 4);
    const std::uint64_t reference[] = {11520ull, 0ull, 1509978240ull, 1215971899390074240ull,
                                       1216172134540287360ull, 607988272756665600ull, 16172922978634559625ull,
                                       8476171486693032832ull, 10595114339597558777ull, 2904607092377533576ull};
    for (std::uint64_t want : reference) CHECK(r.next() == want);
    // uniform() is the top 53 bits over 2^53: 11520 >> 11 = 5
    auto u = RandomStream::fromState(1, 2, 3, 4);
    CHECK(u.uniform() == 5 * 0x1.0p-53);
}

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

TEST_CASE("normal numbers: the moments of the standard normal, and its tail") {
    RandomStream r(7, StreamPurpose::Kick, 3);
    const int n = 400000;
    double m1 = 0, m2 = 0, m3 = 0, m4 = 0;
    int beyond2 = 0;
    for (int k = 0; k < n; ++k) {
        const double z = r.normal();
        m1 += z;
        m2 += z * z;
        m3 += z * z * z;
        m4 += z * z * z * z;
        if (std::fabs(z) > 2) ++beyond2;
    }
    m1 /= n, m2 /= n, m3 /= n, m4 /= n;
    // Standard errors for n draws: 1/sqrt(n) = 0.0016 (mean), sqrt(2/n) = 0.0022 (variance),
    // sqrt(15/n) = 0.006 (third moment), sqrt(96/n) = 0.015 (fourth).
    CHECK(std::fabs(m1) < 0.008);
    CHECK(m2 == doctest::Approx(1.0).epsilon(0.011));
    CHECK(std::fabs(m3) < 0.03);
    CHECK(m4 == doctest::Approx(3.0).epsilon(0.025));
    // P(|z| > 2) = 0.0455: binomial standard error 0.00033
    CHECK(static_cast<double>(beyond2) / n == doctest::Approx(0.0455).epsilon(0.04));
    // The same stream gives the same numbers.
    RandomStream a(7, StreamPurpose::Kick, 3), b(7, StreamPurpose::Kick, 3);
    for (int k = 0; k < 100; ++k) REQUIRE(a.normal() == b.normal());
}
