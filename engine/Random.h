// Portable, seeded random streams.
//
// The standard library's distributions differ between implementations, so
// numbers are made here from raw 64-bit output: xoshiro256** (Blackman &
// Vigna 2018), seeded through SplitMix64. A stream is a pure function of
// (seed, purpose, index), so the kick of tap t needs nothing but t: a run can
// resume from its last snapshot and draw exactly the numbers it would have.
#pragma once

#include <cmath>
#include <cstdint>

namespace tapsim {

// SplitMix64 finaliser: a bijective 64-bit mixing function.
constexpr std::uint64_t splitMix64(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

// What a stream is for; part of the stream's identity.
enum class StreamPurpose : std::uint64_t {
    RunSeed = 1,    // index = run index: the seed of one run from the scene's base seed
    Insertion = 2,  // random sequential insertion of the initial packing
    Kick = 3,       // index = tap: the random kick of that tap
    Sizes = 4,      // the diameters (and species) of a mixture's disks, in insertion order
};

class RandomStream {
public:
    RandomStream(std::uint64_t seed, StreamPurpose purpose, std::uint64_t index) {
        std::uint64_t x = splitMix64(seed ^ splitMix64(static_cast<std::uint64_t>(purpose) ^
                                                       splitMix64(index)));
        for (auto& w : s_) {
            x = splitMix64(x);
            w = x;
        }
    }

    // The generator with its raw xoshiro256** state (not all zero), for the
    // known-answer tests against the reference implementation.
    static RandomStream fromState(std::uint64_t s0, std::uint64_t s1, std::uint64_t s2, std::uint64_t s3) {
        RandomStream r;
        r.s_[0] = s0;
        r.s_[1] = s1;
        r.s_[2] = s2;
        r.s_[3] = s3;
        return r;
    }

    std::uint64_t next() {
        const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }

    // Uniform in [0, 1): the top 53 bits, exactly representable.
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    // Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    // Standard normal, by Marsaglia's polar method (Marsaglia and Bray, SIAM
    // Rev. 6, 260 (1964)): a point uniform in the square is kept when it falls
    // inside the unit disk (pi/4 of the time); it gives two independent
    // normals, of which the second is kept for the next call. Only + * / sqrt
    // and log: no trigonometry.
    double normal() {
        if (hasSpare_) {
            hasSpare_ = false;
            return spare_;
        }
        double u, v, s;
        do {
            u = uniform(-1.0, 1.0);
            v = uniform(-1.0, 1.0);
            s = u * u + v * v;
        } while (s >= 1.0 || s == 0.0);
        const double f = std::sqrt(-2.0 * std::log(s) / s);
        spare_ = v * f;
        hasSpare_ = true;
        return u * f;
    }

private:
    RandomStream() = default;
    static constexpr std::uint64_t rotl(std::uint64_t x, int k) {
        return (x << k) | (x >> (64 - k));
    }
    std::uint64_t s_[4] = {};
    double spare_ = 0;
    bool hasSpare_ = false;
};

// The seed of run `runIndex` of a scene with base seed `baseSeed`.
constexpr std::uint64_t runSeed(std::uint64_t baseSeed, std::uint64_t runIndex) {
    return splitMix64(baseSeed ^ splitMix64(static_cast<std::uint64_t>(StreamPurpose::RunSeed) ^
                                            splitMix64(runIndex)));
}

}  // namespace tapsim
