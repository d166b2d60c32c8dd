#include "LeastSquares.h"

#include <cmath>
#include <memory>

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_multifit_nlinear.h>

#include "GslStatus.h"

namespace tapsim {

namespace {

struct Context {
    const NonlinearProblem* problem;
    std::vector<double> p, r, jac;
};

int residualsCallback(const gsl_vector* x, void* data, gsl_vector* f) {
    auto* c = static_cast<Context*>(data);
    for (std::size_t j = 0; j < c->p.size(); ++j) c->p[j] = gsl_vector_get(x, j);
    if (!c->problem->residuals(c->p, c->r, nullptr)) return GSL_EDOM;
    for (std::size_t i = 0; i < c->r.size(); ++i) {
        if (!std::isfinite(c->r[i])) return GSL_EDOM;
        gsl_vector_set(f, i, c->r[i]);
    }
    return GSL_SUCCESS;
}

int jacobianCallback(const gsl_vector* x, void* data, gsl_matrix* J) {
    auto* c = static_cast<Context*>(data);
    for (std::size_t j = 0; j < c->p.size(); ++j) c->p[j] = gsl_vector_get(x, j);
    if (!c->problem->residuals(c->p, c->r, &c->jac)) return GSL_EDOM;
    const std::size_t n = c->p.size();
    for (std::size_t i = 0; i < c->r.size(); ++i)
        for (std::size_t j = 0; j < n; ++j) {
            if (!std::isfinite(c->jac[i * n + j])) return GSL_EDOM;
            gsl_matrix_set(J, i, j, c->jac[i * n + j]);
        }
    return GSL_SUCCESS;
}

// Fills errors and covariance from the unscaled (J^T J)^-1; false if singular.
bool scaleCovariance(const gsl_matrix* covar, LeastSquaresResult& result) {
    const std::size_t n = covar->size1;
    const double scale = result.dof > 0 ? result.chi2 / result.dof : 0.0;
    result.covariance.assign(n, std::vector<double>(n, 0.0));
    result.errors.assign(n, 0.0);
    bool ok = true;
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j)
            result.covariance[i][j] = gsl_matrix_get(covar, i, j) * scale;
        const double v = result.covariance[i][i];
        // gsl_multifit_nlinear_covar zeroes the rows of dependent columns.
        const double unscaled = gsl_matrix_get(covar, i, i);
        if (!(unscaled > 0.0) || !std::isfinite(unscaled)) ok = false;
        result.errors[i] = std::sqrt(std::max(v, 0.0));
    }
    return ok;
}

}  // namespace

LeastSquaresResult nonlinearLeastSquares(const NonlinearProblem& problem) {
    useGslStatusCodes();
    const std::size_t n = problem.start.size(), m = problem.points;
    LeastSquaresResult result;
    result.parameters = problem.start;
    result.dof = static_cast<int>(m) - static_cast<int>(n);
    if (result.dof < 1) {
        result.message = std::to_string(n) + " parameters need at least " + std::to_string(n + 1) +
                         " points, got " + std::to_string(m);
        return result;
    }
    Context ctx{&problem, std::vector<double>(n), std::vector<double>(m), std::vector<double>(m * n)};
    gsl_multifit_nlinear_fdf fdf{};
    fdf.f = residualsCallback;
    fdf.df = problem.analyticJacobian ? jacobianCallback : nullptr;
    fdf.fvv = nullptr;
    fdf.n = m;
    fdf.p = n;
    fdf.params = &ctx;
    gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
    params.scale = gsl_multifit_nlinear_scale_more;
    std::unique_ptr<gsl_multifit_nlinear_workspace, decltype(&gsl_multifit_nlinear_free)> w(
        gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, m, n),
        gsl_multifit_nlinear_free);
    gsl_vector_const_view x0 = gsl_vector_const_view_array(problem.start.data(), n);
    if (gsl_multifit_nlinear_init(&x0.vector, &fdf, w.get()) != GSL_SUCCESS) {
        result.message = "the model is undefined at the starting point";
        return result;
    }
    int info = 0;
    const int status = gsl_multifit_nlinear_driver(static_cast<std::size_t>(problem.maxIterations),
                                                   1e-10, 1e-10, 1e-12, nullptr, nullptr, &info,
                                                   w.get());
    result.iterations = static_cast<int>(gsl_multifit_nlinear_niter(w.get()));
    const gsl_vector* x = gsl_multifit_nlinear_position(w.get());
    for (std::size_t j = 0; j < n; ++j) result.parameters[j] = gsl_vector_get(x, j);
    const gsl_vector* f = gsl_multifit_nlinear_residual(w.get());
    gsl_blas_ddot(f, f, &result.chi2);
    if (status != GSL_SUCCESS) {
        result.message = std::string("no convergence: ") + gsl_strerror(status);
        return result;
    }
    std::unique_ptr<gsl_matrix, decltype(&gsl_matrix_free)> covar(gsl_matrix_alloc(n, n), gsl_matrix_free);
    const gsl_matrix* J = gsl_multifit_nlinear_jac(w.get());
    gsl_multifit_nlinear_covar(J, 1e-12, covar.get());
    if (!scaleCovariance(covar.get(), result)) {
        result.message = "the parameters are not all determined by the data (singular Jacobian)";
        return result;
    }
    result.converged = true;
    return result;
}

LeastSquaresResult linearLeastSquares(const std::vector<double>& design, const std::vector<double>& y,
                                      const std::vector<double>& sigma, std::size_t parameters) {
    useGslStatusCodes();
    const std::size_t m = y.size(), n = parameters;
    LeastSquaresResult result;
    result.parameters.assign(n, 0.0);
    result.dof = static_cast<int>(m) - static_cast<int>(n);
    if (result.dof < 1) {
        result.message = std::to_string(n) + " parameters need at least " + std::to_string(n + 1) +
                         " points, got " + std::to_string(m);
        return result;
    }
    std::unique_ptr<gsl_matrix, decltype(&gsl_matrix_free)> X(gsl_matrix_alloc(m, n), gsl_matrix_free),
        cov(gsl_matrix_alloc(n, n), gsl_matrix_free);
    std::unique_ptr<gsl_vector, decltype(&gsl_vector_free)> Y(gsl_vector_alloc(m), gsl_vector_free),
        W(gsl_vector_alloc(m), gsl_vector_free), c(gsl_vector_alloc(n), gsl_vector_free);
    for (std::size_t i = 0; i < m; ++i) {
        for (std::size_t j = 0; j < n; ++j) gsl_matrix_set(X.get(), i, j, design[i * n + j]);
        gsl_vector_set(Y.get(), i, y[i]);
        gsl_vector_set(W.get(), i, 1.0 / (sigma[i] * sigma[i]));
    }
    std::unique_ptr<gsl_multifit_linear_workspace, decltype(&gsl_multifit_linear_free)> w(
        gsl_multifit_linear_alloc(m, n), gsl_multifit_linear_free);
    std::size_t rank = 0;
    const int status =
        gsl_multifit_wlinear_tsvd(X.get(), W.get(), Y.get(), 1e-12, c.get(), cov.get(), &result.chi2, &rank, w.get());
    for (std::size_t j = 0; j < n; ++j) result.parameters[j] = gsl_vector_get(c.get(), j);
    if (status != GSL_SUCCESS || rank < n) {
        result.message = "the parameters are not all determined by the data (rank " +
                         std::to_string(rank) + " of " + std::to_string(n) + ")";
        return result;
    }
    // gsl_multifit_wlinear returns (X^T W X)^-1, unscaled: scale it like the nonlinear case.
    if (!scaleCovariance(cov.get(), result)) {
        result.message = "the parameters are not all determined by the data";
        return result;
    }
    result.converged = true;
    return result;
}

}  // namespace tapsim
