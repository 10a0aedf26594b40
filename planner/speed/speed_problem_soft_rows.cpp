#include "planner/speed/speed_problem_soft_rows.hpp"

#include <algorithm>

#include "planner/solvers/nlp.hpp"

namespace inlane {

void SoftenableConstraintSet::build_rows(int slack_begin) {
  slack_begin_ = slack_begin;
  rows_.clear();
  columns_per_logical_.clear();
  hessian_per_logical_.clear();
  std::vector<int> cols;
  Triplets hess;
  rows_.reserve(2 * logical_count());
  columns_per_logical_.reserve(logical_count()), hessian_per_logical_.reserve(logical_count());
  for (int k = 0; k < logical_count(); ++k) {
    double lo = 0.0, hi = 0.0;
    logical_bounds(k, lo, hi);
    if (slack_begin_ < 0) {
      rows_.push_back({k, 0});
    } else {
      if (hi < kNlpInfinity) rows_.push_back({k, +1});
      if (lo > -kNlpInfinity) rows_.push_back({k, -1});
    }
    cols.clear();
    logical_columns(k, cols);
    columns_per_logical_.push_back(static_cast<int>(cols.size()));
    hess.rows.clear();
    hess.cols.clear();
    logical_hessian_structure(k, hess);
    hessian_per_logical_.push_back(static_cast<int>(hess.rows.size()));
  }
}

void SoftenableConstraintSet::bounds(double* lower, double* upper) const {
  for (size_t r = 0; r < rows_.size(); ++r) {
    double lo = 0.0, hi = 0.0;
    logical_bounds(rows_[r].k, lo, hi);
    lower[r] = rows_[r].side > 0 ? -kNlpInfinity : lo;
    upper[r] = rows_[r].side < 0 ? kNlpInfinity : hi;
  }
}

void SoftenableConstraintSet::values(const double* x, double* g) const {
  for (size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    g[r] = logical_value(x, row.k);
    if (row.side != 0) g[r] -= row.side * x[slack_begin_ + row.k];
  }
}

void SoftenableConstraintSet::jacobian_structure(Triplets& out) const {
  std::vector<int> cols;
  for (size_t r = 0; r < rows_.size(); ++r) {
    cols.clear();
    logical_columns(rows_[r].k, cols);
    for (int c : cols) out.add(static_cast<int>(r), c);
    if (rows_[r].side != 0) out.add(static_cast<int>(r), slack_begin_ + rows_[r].k);
  }
}

void SoftenableConstraintSet::jacobian_values(const double* x, double* values) const {
  int at = 0;
  for (const Row& row : rows_) {
    logical_gradient(x, row.k, values + at);
    at += columns_per_logical_[row.k];
    if (row.side != 0) values[at++] = -row.side;
  }
}

void SoftenableConstraintSet::hessian_structure(Triplets& out) const {
  for (int k = 0; k < logical_count(); ++k) logical_hessian_structure(k, out);
}

void SoftenableConstraintSet::hessian_values(const double* x, const double* lambda, double* values) const {
  // Both sides of a softened constraint share h_k: their multipliers add up (the rows
  // of one k are consecutive, build_rows; no scratch vector: this runs every iteration).
  int at = 0;
  size_t r = 0;
  for (int k = 0; k < logical_count(); ++k) {
    double weight = 0.0;
    while (r < rows_.size() && rows_[r].k == k) weight += lambda[r++];
    logical_hessian_values(x, k, weight, values + at);
    at += hessian_per_logical_[k];
  }
}

double SoftenableConstraintSet::violation(const double* x) const {
  double worst = 0.0;
  for (int k = 0; k < logical_count(); ++k) {
    double lo = 0.0, hi = 0.0;
    logical_bounds(k, lo, hi);
    const double h = logical_value(x, k);
    worst = std::max({worst, lo - h, h - hi});
  }
  return worst;
}

void SoftenableConstraintSet::fit_slacks(double* x) const {
  if (slack_begin_ < 0) return;
  for (int k = 0; k < logical_count(); ++k) {
    double lo = 0.0, hi = 0.0;
    logical_bounds(k, lo, hi);
    const double h = logical_value(x, k);
    x[slack_begin_ + k] = std::max({0.0, lo - h, h - hi});
  }
}

}  // namespace inlane
