// Weighted nonlinear least squares (GSL multifit_nlinear, trust region with
// Levenberg-Marquardt steps) and weighted linear least squares.
//
// The problem minimises chi^2 = sum_i r_i(p)^2 with r_i = (model_i(p) - y_i) / sigma_i.
// The caller supplies the residuals and, where it has them, the Jacobian
// dr_i/dp_j (else GSL differences them). Standard errors are the square roots
// of the diagonal of cov = (J^T J)^-1 chi^2 / dof: scaling by chi^2/dof makes
// them honest when the sigmas are only relative (or absent, sigma = 1).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace tapsim {

struct LeastSquaresResult {
    std::vector<double> parameters;
    std::vector<double> errors;                   // sqrt(diag(cov)); NaN-free when converged
    std::vector<std::vector<double>> covariance;  // scaled by chi^2 / dof
    double chi2 = 0.0;
    int dof = 0;
    int iterations = 0;
    bool converged = false;
    std::string message;  // why it did not converge, or "" when it did
};

struct NonlinearProblem {
    std::size_t points = 0;
    std::vector<double> start;
    // residuals(p, r, jacobian): fills r (points values) and, when jacobian is
    // not null, the row-major points x parameters matrix dr_i/dp_j.
    // Returns false where the model is undefined at p (the step is then rejected).
    std::function<bool(const std::vector<double>& p, std::vector<double>& r,
                       std::vector<double>* jacobian)>
        residuals;
    bool analyticJacobian = true;
    int maxIterations = 500;
};

LeastSquaresResult nonlinearLeastSquares(const NonlinearProblem& problem);

// y_i = sum_j p_j f_j(x_i) with weights 1/sigma_i^2: `design` is row-major
// points x parameters. Same error convention as above.
LeastSquaresResult linearLeastSquares(const std::vector<double>& design,
                                      const std::vector<double>& y,
                                      const std::vector<double>& sigma, std::size_t parameters);

}  // namespace tapsim
