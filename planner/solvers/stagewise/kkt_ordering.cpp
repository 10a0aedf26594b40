#include "planner/solvers/stagewise/kkt_ordering.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace inlane {
namespace {

// Stage of each row: the earliest stage of its free columns; a row whose earliest column
// is fixed goes first into that stage (before its variables: the rows pinning the first
// free stage to a fixed start then do not widen its block).
std::vector<int> row_stages(const NlpProblem& problem, const std::vector<int>& variable_stage,
                            const std::vector<char>& fixed) {
  std::vector<int> stage(problem.num_constraints(), -1);
  const SparsityPattern& jac = problem.jacobian_pattern();
  for (int k = 0; k < jac.nonzeros(); ++k) {
    if (fixed[jac.cols[k]]) continue;
    int& s = stage[jac.rows[k]];
    const int c = variable_stage[jac.cols[k]];
    s = s < 0 ? c : std::min(s, c);
  }
  for (int& s : stage) s = std::max(s, 0);  // a row without columns: anywhere
  return stage;
}

// Rows whose earliest column (fixed or not) lies before their stage.
std::vector<char> leading_rows(const NlpProblem& problem, const std::vector<int>& variable_stage,
                               const std::vector<int>& row_stage) {
  std::vector<char> leading(problem.num_constraints(), 0);
  const SparsityPattern& jac = problem.jacobian_pattern();
  for (int k = 0; k < jac.nonzeros(); ++k)
    if (variable_stage[jac.cols[k]] < row_stage[jac.rows[k]]) leading[jac.rows[k]] = 1;
  return leading;
}

// The half-bandwidth, and each row's first column (order.first_column) on the way.
int bandwidth(const NlpProblem& problem, KktOrdering& order, const std::vector<char>& fixed) {
  int b = 0;
  std::vector<int>& first = order.first_column;
  first.resize(order.size);
  for (int p = 0; p < order.size; ++p) first[p] = p;
  const auto widen = [&b, &first](int p, int q) {
    b = std::max(b, std::abs(p - q));
    first[std::max(p, q)] = std::min(first[std::max(p, q)], std::min(p, q));
  };
  const SparsityPattern& hes = problem.hessian_pattern();
  for (int k = 0; k < hes.nonzeros(); ++k)
    if (!fixed[hes.rows[k]] && !fixed[hes.cols[k]])
      widen(order.variable_position[hes.rows[k]], order.variable_position[hes.cols[k]]);
  const SparsityPattern& jac = problem.jacobian_pattern();
  for (int k = 0; k < jac.nonzeros(); ++k)
    if (order.row_position[jac.rows[k]] >= 0 && !fixed[jac.cols[k]])
      widen(order.row_position[jac.rows[k]], order.variable_position[jac.cols[k]]);
  return b;
}

}  // namespace

KktOrdering order_kkt(const NlpProblem& problem, const std::vector<int>& variable_stage,
                      const std::vector<char>& fixed, const std::vector<char>& in_kkt,
                      int max_half_bandwidth) {
  const int n = problem.num_variables(), m = problem.num_constraints();
  if (static_cast<int>(variable_stage.size()) != n || static_cast<int>(in_kkt.size()) != m ||
      static_cast<int>(fixed.size()) != n)
    throw std::invalid_argument("kkt ordering: one stage per variable and one flag per row needed");
  const std::vector<int> rstage = row_stages(problem, variable_stage, fixed);
  int stages = 0;
  for (int s : variable_stage) stages = std::max(stages, s + 1);
  for (int s : rstage) stages = std::max(stages, s + 1);
  const std::vector<char> leading = leading_rows(problem, variable_stage, rstage);
  // Counting sort by stage; within a stage, leading rows, variables, then the other
  // rows, each in index order.
  std::vector<int> count(stages + 1, 0);
  for (int j = 0; j < n; ++j) ++count[variable_stage[j] + 1];
  for (int r = 0; r < m; ++r)
    if (in_kkt[r]) ++count[rstage[r] + 1];
  for (int s = 0; s < stages; ++s) count[s + 1] += count[s];
  KktOrdering order;
  order.variable_position.assign(n, -1);
  order.row_position.assign(m, -1);
  std::vector<int> cursor(count.begin(), count.end() - 1);
  for (int r = 0; r < m; ++r)
    if (in_kkt[r] && leading[r]) order.row_position[r] = cursor[rstage[r]]++;
  for (int j = 0; j < n; ++j) order.variable_position[j] = cursor[variable_stage[j]]++;
  for (int r = 0; r < m; ++r)
    if (in_kkt[r] && !leading[r]) order.row_position[r] = cursor[rstage[r]]++;
  order.size = count[stages];
  order.half_bandwidth = bandwidth(problem, order, fixed);
  if (order.half_bandwidth > max_half_bandwidth)
    throw std::invalid_argument("kkt ordering: half-bandwidth " + std::to_string(order.half_bandwidth) +
                                " exceeds " + std::to_string(max_half_bandwidth) +
                                " (rows or Hessian entries couple stages that are not neighbours)");
  return order;
}

}  // namespace inlane
