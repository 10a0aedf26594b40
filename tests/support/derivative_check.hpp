#pragma once
// Central finite differences against an NlpProblem's exact gradient, constraint Jacobian
// and Lagrangian Hessian. The comparison is dense, so it also catches a nonzero that the
// sparsity pattern misses.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "planner/solvers/nlp.hpp"

namespace inlane::testing {

struct DerivativeMismatch {
  double worst_error = 0.0;  // max |exact - fd| / (1 + |fd|)
  std::string where;         // e.g. "jacobian(3,7): exact 1.2 fd 1.5"
};

struct DerivativeCheck {
  DerivativeMismatch gradient, jacobian, hessian;
};

namespace detail {

inline void note(DerivativeMismatch& m, double exact, double fd, const std::string& what, int i, int j) {
  const double error = std::abs(exact - fd) / (1.0 + std::abs(fd));
  if (error > m.worst_error) {
    m.worst_error = error;
    std::ostringstream out;
    out << what << '(' << i << ',' << j << "): exact " << exact << " fd " << fd;
    m.where = out.str();
  }
}

inline std::vector<double> dense_jacobian(const NlpProblem& p, const std::vector<double>& x) {
  const int n = p.num_variables(), m = p.num_constraints();
  const auto& pattern = p.jacobian_pattern();
  std::vector<double> values(pattern.nonzeros()), dense(static_cast<size_t>(m) * n, 0.0);
  p.jacobian_values(x.data(), values.data());
  for (int k = 0; k < pattern.nonzeros(); ++k) dense[static_cast<size_t>(pattern.rows[k]) * n + pattern.cols[k]] += values[k];
  return dense;
}

// Gradient of sigma*f + lambda^T g.
inline std::vector<double> lagrangian_gradient(const NlpProblem& p, const std::vector<double>& x,
                                               double sigma, const std::vector<double>& lambda) {
  const int n = p.num_variables(), m = p.num_constraints();
  std::vector<double> grad(n);
  p.objective_gradient(x.data(), grad.data());
  for (double& g : grad) g *= sigma;
  const auto jac = dense_jacobian(p, x);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) grad[i] += lambda[j] * jac[static_cast<size_t>(j) * n + i];
  return grad;
}

}  // namespace detail

// Compares at x with multipliers lambda (size m) and objective factor sigma.
inline DerivativeCheck check_derivatives(const NlpProblem& p, const std::vector<double>& x,
                                         const std::vector<double>& lambda, double sigma = 1.0,
                                         double step = 1e-6) {
  const int n = p.num_variables(), m = p.num_constraints();
  DerivativeCheck check;
  std::vector<double> grad(n);
  p.objective_gradient(x.data(), grad.data());
  const auto jac = detail::dense_jacobian(p, x);

  const auto& hp = p.hessian_pattern();
  std::vector<double> hvalues(hp.nonzeros()), hess(static_cast<size_t>(n) * n, 0.0);
  p.hessian_values(x.data(), sigma, lambda.data(), hvalues.data());
  for (int k = 0; k < hp.nonzeros(); ++k) {
    const int r = std::max(hp.rows[k], hp.cols[k]), c = std::min(hp.rows[k], hp.cols[k]);
    hess[static_cast<size_t>(r) * n + c] += hvalues[k];
  }

  std::vector<double> xp = x, xm = x, gp(m), gm(m);
  for (int i = 0; i < n; ++i) {
    const double h = step * std::max(1.0, std::abs(x[i]));
    xp[i] = x[i] + h;
    xm[i] = x[i] - h;
    detail::note(check.gradient, grad[i], (p.objective(xp.data()) - p.objective(xm.data())) / (2 * h), "gradient", i, 0);
    if (m > 0) {
      p.constraints(xp.data(), gp.data());
      p.constraints(xm.data(), gm.data());
      for (int j = 0; j < m; ++j)
        detail::note(check.jacobian, jac[static_cast<size_t>(j) * n + i], (gp[j] - gm[j]) / (2 * h), "jacobian", j, i);
    }
    const auto lp = detail::lagrangian_gradient(p, xp, sigma, lambda);
    const auto lm = detail::lagrangian_gradient(p, xm, sigma, lambda);
    for (int r = i; r < n; ++r)  // column i of the lower triangle
      detail::note(check.hessian, hess[static_cast<size_t>(r) * n + i], (lp[r] - lm[r]) / (2 * h), "hessian", r, i);
    xp[i] = xm[i] = x[i];
  }
  return check;
}

}  // namespace inlane::testing
