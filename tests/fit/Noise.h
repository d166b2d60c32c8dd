// A seeded, portable Gaussian stream for the fit tests (GSL mt19937 +
// gsl_ran_gaussian: the same numbers on every platform).
#pragma once

#include <memory>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

class Noise {
public:
    explicit Noise(unsigned long seed) : rng_(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free) {
        gsl_rng_set(rng_.get(), seed);
    }
    double operator()(double sigma) { return gsl_ran_gaussian(rng_.get(), sigma); }

private:
    std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng_;
};
