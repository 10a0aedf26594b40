#pragma once
// The order of the unknowns of the reduced KKT system [H + Sx, J^T; J, -D] (Sx: the
// barrier terms of the bounds, D: diagonal, from the rows' slacks): stage by stage, each
// stage's variables then the rows whose earliest variable is in that stage. The
// half-bandwidth follows from the problem's patterns (Hessian and Jacobian), so any
// problem whose rows couple neighbouring stages gets a narrow band.
#include <vector>

#include "planner/solvers/nlp.hpp"

namespace inlane {

struct KktOrdering {
  std::vector<int> variable_position;  // per variable
  std::vector<int> row_position;       // per constraint row; -1 for rows left out
  int size = 0;
  int half_bandwidth = 0;
  // Per position, the first column of its row's nonzeros in the lower triangle (the
  // matrix's envelope, which its LDL^T factor keeps: banded_ldlt.hpp).
  std::vector<int> first_column;
};

// variable_stage: one stage index (>= 0) per variable; fixed: per variable, whether its
// bounds fix it (its column is not assembled: it neither places a row nor widens the
// band; a row placed by it alone would meet a zero pivot); in_kkt: per row, whether it
// has a multiplier in the system (rows without finite bounds do not).
// Throws std::invalid_argument when the band is wider than max_half_bandwidth.
KktOrdering order_kkt(const NlpProblem& problem, const std::vector<int>& variable_stage,
                      const std::vector<char>& fixed, const std::vector<char>& in_kkt, int max_half_bandwidth);

}  // namespace inlane
