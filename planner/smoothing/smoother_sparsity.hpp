#pragma once
// Building the fixed sparsity patterns of the Phase I problem: every piece registers the
// entries it writes once, at construction, and keeps their indices (ifopt style).
#include <map>
#include <utility>

#include "planner/solvers/nlp.hpp"

namespace inlane {

// Lower-triangle Hessian entries; two pieces touching the same (row, col) share it.
class HessianPatternBuilder {
 public:
  int entry(int row, int col) {
    if (row < col) std::swap(row, col);
    const auto [it, inserted] = index_.try_emplace({row, col}, pattern_.nonzeros());
    if (inserted) {
      pattern_.rows.push_back(row);
      pattern_.cols.push_back(col);
    }
    return it->second;
  }
  const SparsityPattern& pattern() const { return pattern_; }

 private:
  std::map<std::pair<int, int>, int> index_;
  SparsityPattern pattern_;
};

// Jacobian entries are never shared: each piece appends its own.
inline int append_entry(SparsityPattern& pattern, int row, int col) {
  pattern.rows.push_back(row);
  pattern.cols.push_back(col);
  return pattern.nonzeros() - 1;
}

}  // namespace inlane
