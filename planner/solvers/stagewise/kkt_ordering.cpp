#include "planner/solvers/stagewise/kkt_ordering.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace inlane {
namespace {

// Stage of each row: the earliest stage of its columns.
std::vector<int> row_stages(const NlpProblem& problem, const std::vector<int>& variable_stage) {
  std::vector<int> stage(problem.num_constraints(), -1);
  const SparsityPattern& jac = problem.jacobian_pattern();
  for (int k = 0; k < jac.nonzeros(); ++k) {
    int& s = stage[jac.rows[k]];
    const int c = variable_stage[jac.cols[k]];
    s = s < 0 ? c : std::min(s, c);
  }
  for (int& s : stage) s = std::max(s, 0);  // a row without columns: anywhere
  return stage;
}

int bandwidth(const NlpProblem& problem, const KktOrdering& order) {
  int b = 0;
  const auto widen = [&b](int p, int q) { b = std::max(b, std::abs(p - q)); };
  const SparsityPattern& hes = problem.hessian_pattern();
  for (int k = 0; k < hes.nonzeros(); ++k)
    widen(order.variable_position[hes.rows[k]], order.variable_position[hes.cols[k]]);
  const SparsityPattern& jac = problem.jacobian_pattern();
  for (int k = 0; k < jac.nonzeros(); ++k)
    if (order.row_position[jac.rows[k]] >= 0)
      widen(order.row_position[jac.rows[k]], order.variable_position[jac.cols[k]]);
  return b;
}

}  // namespace

KktOrdering order_kkt(const NlpProblem& problem, const std::vector<int>& variable_stage,
                      const std::vector<char>& in_kkt, int max_half_bandwidth) {
  const int n = problem.num_variables(), m = problem.num_constraints();
  if (static_cast<int>(variable_stage.size()) != n || static_cast<int>(in_kkt.size()) != m)
    throw std::invalid_argument("kkt ordering: one stage per variable and one flag per row needed");
  const std::vector<int> rstage = row_stages(problem, variable_stage);
  int stages = 0;
  for (int s : variable_stage) stages = std::max(stages, s + 1);
  for (int s : rstage) stages = std::max(stages, s + 1);
  // Counting sort by stage; within a stage, variables before rows, each in index order.
  std::vector<int> count(stages + 1, 0);
  for (int j = 0; j < n; ++j) ++count[variable_stage[j] + 1];
  for (int r = 0; r < m; ++r)
    if (in_kkt[r]) ++count[rstage[r] + 1];
  for (int s = 0; s < stages; ++s) count[s + 1] += count[s];
  KktOrdering order;
  order.variable_position.assign(n, -1);
  order.row_position.assign(m, -1);
  std::vector<int> cursor(count.begin(), count.end() - 1);
  for (int j = 0; j < n; ++j) order.variable_position[j] = cursor[variable_stage[j]]++;
  for (int r = 0; r < m; ++r)
    if (in_kkt[r]) order.row_position[r] = cursor[rstage[r]]++;
  order.size = count[stages];
  order.half_bandwidth = bandwidth(problem, order);
  if (order.half_bandwidth > max_half_bandwidth)
    throw std::invalid_argument("kkt ordering: half-bandwidth " + std::to_string(order.half_bandwidth) +
                                " exceeds " + std::to_string(max_half_bandwidth) +
                                " (rows or Hessian entries couple stages that are not neighbours)");
  return order;
}

}  // namespace inlane
