// Phase II's NLP: each piece alone, the assembled problem (hard and softened) and the
// condensed problem against finite differences, and the assembly against Ipopt's own
// derivative checker.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <set>
#include <sstream>

#include "planner/geometry/curvature_envelope.hpp"
#include "planner/solvers/ipopt_solver.hpp"
#include "planner/speed/speed_condensed_problem.hpp"
#include "planner/speed/speed_problem.hpp"
#include "planner/speed/speed_problem_centripetal.hpp"
#include "planner/speed/speed_problem_envelope.hpp"
#include "planner/speed/speed_problem_kinematics.hpp"
#include "planner/speed/speed_problem_path_time.hpp"
#include "tests/support/derivative_check.hpp"

namespace inlane {
namespace {

constexpr int kPoints = 12;
constexpr double kDt = 0.1;
constexpr std::uint32_t kSeed = 7;
constexpr double kFdTol = 1e-6;
constexpr double kFdHessTol = 1e-5;

// A smooth test road with nonzero kappa, kappa' and kappa'' everywhere.
CurvatureJet wavy(double s) {
  return {0.08 * std::sin(0.05 * s) + 0.03 * std::cos(0.11 * s),
          0.004 * std::cos(0.05 * s) - 0.0033 * std::sin(0.11 * s),
          -0.0002 * std::sin(0.05 * s) - 0.000363 * std::cos(0.11 * s)};
}

TEST(SpeedProblemTest, WavyCurvatureDerivativesAreConsistent) {
  for (double s : {0.0, 7.0, 33.0}) {
    const double h = 1e-5;
    EXPECT_NEAR(wavy(s).dkappa, (wavy(s + h).kappa - wavy(s - h).kappa) / (2 * h), 1e-8);
    EXPECT_NEAR(wavy(s).d2kappa, (wavy(s + h).dkappa - wavy(s - h).dkappa) / (2 * h), 1e-8);
  }
}

// One piece as an NLP of its own, so the finite-difference check sees it alone.
class ConstraintPieceProblem : public NlpProblem {
 public:
  ConstraintPieceProblem(std::unique_ptr<SpeedConstraintSet> set, int variables)
      : set_(std::move(set)), n_(variables) {
    Triplets j, h;
    set_->jacobian_structure(j);
    jac_.rows = j.rows;
    jac_.cols = j.cols;
    set_->hessian_structure(h);
    hess_.rows = h.rows;
    hess_.cols = h.cols;
  }
  int num_variables() const override { return n_; }
  int num_constraints() const override { return set_->rows(); }
  void variable_bounds(double*, double*) const override {}
  void constraint_bounds(double* lo, double* hi) const override { set_->bounds(lo, hi); }
  void initial_point(double*) const override {}
  double objective(const double*) const override { return 0.0; }
  void objective_gradient(const double*, double* g) const override { std::fill(g, g + n_, 0.0); }
  void constraints(const double* x, double* g) const override { set_->values(x, g); }
  const SparsityPattern& jacobian_pattern() const override { return jac_; }
  void jacobian_values(const double* x, double* v) const override { set_->jacobian_values(x, v); }
  const SparsityPattern& hessian_pattern() const override { return hess_; }
  void hessian_values(const double* x, double, const double* lambda, double* v) const override {
    set_->hessian_values(x, lambda, v);
  }

 private:
  std::unique_ptr<SpeedConstraintSet> set_;
  int n_;
  SparsityPattern jac_, hess_;
};

class CostPieceProblem : public NlpProblem {
 public:
  CostPieceProblem(std::unique_ptr<SpeedCostTerm> term, int variables) : term_(std::move(term)), n_(variables) {
    Triplets h;
    term_->hessian_structure(h);
    hess_.rows = h.rows;
    hess_.cols = h.cols;
  }
  int num_variables() const override { return n_; }
  int num_constraints() const override { return 0; }
  void variable_bounds(double*, double*) const override {}
  void constraint_bounds(double*, double*) const override {}
  void initial_point(double*) const override {}
  double objective(const double* x) const override { return term_->value(x); }
  void objective_gradient(const double* x, double* g) const override {
    std::fill(g, g + n_, 0.0);
    term_->add_gradient(x, g);
  }
  void constraints(const double*, double*) const override {}
  const SparsityPattern& jacobian_pattern() const override { return jac_; }
  void jacobian_values(const double*, double*) const override {}
  const SparsityPattern& hessian_pattern() const override { return hess_; }
  void hessian_values(const double* x, double sigma, const double*, double* v) const override {
    term_->hessian_values(x, sigma, v);
  }

 private:
  std::unique_ptr<SpeedCostTerm> term_;
  int n_;
  SparsityPattern jac_, hess_;
};

std::vector<double> random_point(int count, std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<double> x(count);
  for (double& v : x) v = u(rng);
  return x;
}

// States that look like driving: s increasing, v in [2, 12], a in [-2, 2]; slacks > 0.
std::vector<double> driving_point(const SpeedLayout& L, int slacks, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(L.state_count() + slacks);
  double s = 3.0;
  for (int i = 0; i < L.n; ++i) {
    x[L.v(i)] = 2.0 + 10.0 * u(rng);
    x[L.a(i)] = -2.0 + 4.0 * u(rng);
    s += 0.5 + u(rng);
    x[L.s(i)] = s;
  }
  for (int k = 0; k < slacks; ++k) x[L.state_count() + k] = 0.1 + u(rng);
  return x;
}

void expect_exact(const NlpProblem& p, const std::vector<double>& x, std::mt19937& rng, const char* what) {
  const auto lambda = random_point(p.num_constraints(), rng, -2.0, 2.0);
  const auto check = testing::check_derivatives(p, x, lambda, 0.7);
  EXPECT_LT(check.gradient.worst_error, kFdTol) << what << ": " << check.gradient.where;
  EXPECT_LT(check.jacobian.worst_error, kFdTol) << what << ": " << check.jacobian.where;
  EXPECT_LT(check.hessian.worst_error, kFdHessTol) << what << ": " << check.hessian.where;
}

SpeedEnvelope test_envelope() {
  SpeedLimits lim;
  return SpeedEnvelope(wavy, 200.0, lim, {{20.0, 40.0, 8.0}}, {});
}

TEST(SpeedProblemTest, EveryPieceAloneMatchesFiniteDifferences) {
  std::mt19937 rng(kSeed);
  const SpeedLayout L{kPoints};
  const int slacks = kPoints;
  const int vars = L.state_count() + slacks;
  const int slack0 = L.state_count();
  const SpeedEnvelope env = test_envelope();
  std::vector<int> pts;
  for (int i = 1; i < kPoints; ++i) pts.push_back(i);
  std::vector<double> lo(kPoints, -kNlpInfinity), hi(kPoints, kNlpInfinity);
  for (int i = 0; i < kPoints; ++i) hi[i] = 5.0 + i;
  lo[3] = 1.0;

  const GridCurvature wavy_at_points(wavy, kPoints);  // the pieces' curvature, as SpeedProblem's
  std::vector<std::pair<const char*, std::unique_ptr<SpeedConstraintSet>>> sets;
  sets.emplace_back("continuity", std::make_unique<ContinuityConstraints>(L, kDt));
  sets.emplace_back("jerk", std::make_unique<JerkRateConstraints>(L, kDt, -4.0, 4.0));
  sets.emplace_back("progress", std::make_unique<ProgressConstraints>(L));
  sets.emplace_back("centripetal hard", std::make_unique<CentripetalConstraints>(L, wavy_at_points, 2.0, pts));
  sets.emplace_back("centripetal soft", std::make_unique<CentripetalConstraints>(L, wavy_at_points, 2.0, pts, slack0));
  // The envelope of the guide line's and the lanes' curvature (what the loop plans with).
  const auto lanes = std::make_shared<const CurvatureEnvelope>(
      wavy, 200.0, std::vector<CurvatureSpan>{{5.0, 6.5, 0.3}, {6.5, 9.0, -0.1}, {12.0, 20.0, 0.15}});
  const GridCurvature lanes_at_points(curvature_function(lanes), kPoints);
  sets.emplace_back("centripetal lane envelope",
                    std::make_unique<CentripetalConstraints>(L, lanes_at_points, 2.0, pts, slack0));
  sets.emplace_back("envelope soft", std::make_unique<EnvelopeConstraints>("env", L, env, pts, slack0, 0.01));
  sets.emplace_back("path-time soft", std::make_unique<PathTimeConstraints>(L, pts, lo, hi, slack0));
  sets.emplace_back("stop line soft", std::make_unique<StopLineConstraint>(L, 14.0, 2.0, slack0));
  for (auto& [what, set] : sets) {
    const ConstraintPieceProblem p(std::move(set), vars);
    for (int trial = 0; trial < 3; ++trial) expect_exact(p, driving_point(L, slacks, rng), rng, what);
  }

  TerminalTarget target{40.0, 3.0, 0.5, 2.0, 3.0, 4.0};
  std::vector<std::pair<const char*, std::unique_ptr<SpeedCostTerm>>> costs;
  costs.emplace_back("accel", std::make_unique<AccelerationCost>(L, 1.3));
  costs.emplace_back("jerk", std::make_unique<JerkCost>(L, 0.7, kDt));
  costs.emplace_back("centripetal", std::make_unique<CentripetalCost>(L, wavy_at_points, 0.9));
  costs.emplace_back("ref speed", std::make_unique<ReferenceSpeedCost>(L, 0.4, 9.0));
  costs.emplace_back("terminal", std::make_unique<TerminalCost>(L, target));
  costs.emplace_back("slack", std::make_unique<SlackPenalty>(slack0, slacks, 50.0));
  for (auto& [what, term] : costs) {
    const CostPieceProblem p(std::move(term), vars);
    for (int trial = 0; trial < 3; ++trial) expect_exact(p, driving_point(L, slacks, rng), rng, what);
  }
}

SpeedProblemDefinition full_definition(bool soft, const SpeedEnvelope& env) {
  SpeedProblemDefinition def;
  def.num_points = kPoints;
  def.dt_s = kDt;
  def.start = {3.0, 8.0, 0.5};
  def.v_ref_mps = 12.0;
  def.weights = {1.0, 0.5, 2.0, 0.3, 0.0, 1.0, 1.0};
  def.terminal = {0.0, 12.0, 0.0, 0.0, 1.0, 1.0};
  def.curvature = wavy;
  def.end_envelope = &env;
  def.limit_envelope = &env;
  def.s_min.assign(kPoints, -kNlpInfinity);
  def.s_max.assign(kPoints, kNlpInfinity);
  def.s_max[kPoints - 1] = 12.0;
  def.s_min[2] = 3.5;
  def.stop_line_s = 16.0;
  def.soft = soft;
  def.slack_weight = 50.0;  // small enough for clean finite differences
  return def;
}

TEST(SpeedProblemTest, AssembledProblemMatchesFiniteDifferencesHardAndSoft) {
  std::mt19937 rng(kSeed + 1);
  const SpeedEnvelope env = test_envelope();
  for (bool soft : {false, true}) {
    const SpeedProblem p(full_definition(soft, env));
    EXPECT_EQ(p.num_variables(), 3 * kPoints + (soft ? p.slack_count() : 0));
    if (soft) {
      EXPECT_GT(p.slack_count(), 0);
    }
    for (int trial = 0; trial < 3; ++trial)
      expect_exact(p, driving_point(p.layout(), p.slack_count(), rng), rng, soft ? "soft" : "hard");
  }
}

TEST(SpeedProblemTest, HessianPatternIsUniqueLowerTriangle) {
  const SpeedEnvelope env = test_envelope();
  const SpeedProblem p(full_definition(true, env));
  const auto& h = p.hessian_pattern();
  std::set<std::pair<int, int>> seen;
  for (int k = 0; k < h.nonzeros(); ++k) {
    EXPECT_GE(h.rows[k], h.cols[k]);
    EXPECT_TRUE(seen.insert({h.rows[k], h.cols[k]}).second) << h.rows[k] << "," << h.cols[k];
  }
  // Banded: each point couples only its own s, v, a and the neighbouring a.
  EXPECT_LT(h.nonzeros(), 7 * kPoints);
}

TEST(SpeedProblemTest, IpoptDerivativeCheckerFindsNoError) {
  const SpeedEnvelope env = test_envelope();
  for (bool soft : {false, true}) {
    SpeedProblemDefinition def = full_definition(soft, env);
    std::mt19937 rng(kSeed + 2);
    def.initial_states = driving_point(SpeedLayout{kPoints}, 0, rng);
    def.slack_weight = 1.0;  // Ipopt's tiny perturbation needs a small objective
    const SpeedProblem p(def);
    const DerivativeCheckReport report = ipopt_derivative_check(p);
    std::string errors;
    std::istringstream lines(report.output);
    for (std::string line; std::getline(lines, line);)
      if (line.find(" v ") != std::string::npos || line.find("*") == 0) errors += line + "\n";
    EXPECT_EQ(report.errors, 0) << (soft ? "soft\n" : "hard\n") << errors.substr(0, 4000);
  }
}

TEST(SpeedProblemTest, CondensedProblemIsTheSameModelWithExactDerivatives) {
  std::mt19937 rng(kSeed + 3);
  const SpeedEnvelope env = test_envelope();
  for (bool soft : {false, true}) {
    const SpeedProblem full(full_definition(soft, env));
    const SpeedCondensedProblem condensed(full);
    EXPECT_EQ(condensed.num_variables(), kPoints - 1 + full.slack_count());
    for (int trial = 0; trial < 3; ++trial) {
      std::vector<double> u = random_point(condensed.num_variables(), rng, -3.0, 3.0);
      for (int k = kPoints - 1; k < condensed.num_variables(); ++k) u[k] = std::abs(u[k]);
      expect_exact(condensed, u, rng, soft ? "condensed soft" : "condensed hard");
      // Same objective as the full problem at the expanded point, which satisfies the
      // continuity equalities exactly.
      const auto x = condensed.full_point(u.data());
      EXPECT_DOUBLE_EQ(condensed.objective(u.data()), full.objective(x.data()));
      std::vector<double> g(full.num_constraints());
      full.constraints(x.data(), g.data());
      const int rows = full.constraint_sets()[0]->rows();
      for (int r = 0; r < rows; ++r) EXPECT_NEAR(g[r], 0.0, 1e-12) << "continuity row " << r;
      // And the round trip recovers the jerks.
      const auto back = condensed.condensed_point(x);
      for (int k = 0; k < kPoints - 1; ++k) EXPECT_NEAR(back[k], std::clamp(u[k], -4.0, 4.0), 1e-9);
    }
  }
}

}  // namespace
}  // namespace inlane
