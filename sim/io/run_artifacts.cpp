#include "sim/io/run_artifacts.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/io/steps_csv.hpp"

namespace inlane::sim {
namespace {

std::ofstream open_csv(const std::string& path, const char* header) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << header << '\n';
  out.flush();
  return out;
}

// The path-time graph's "unbounded" sides are +-kNlpInfinity; the CSV says inf.
double bound(double value) {
  if (value <= -kNlpInfinity) return -kNoValue;
  if (value >= kNlpInfinity) return kNoValue;
  return value;
}

}  // namespace

RunArtifacts::RunArtifacts(const std::string& out_dir)
    : guide_(open_csv(out_dir + "/guide_line.csv", "build,s,x,y,theta,kappa,dkappa")),
      knots_(open_csv(out_dir + "/knots.csv", "build,x,y")),
      plans_(open_csv(out_dir + "/plans.csv", "t0,t,s,v,a,jerk")),
      path_time_(open_csv(out_dir + "/path_time.csv", "t0,t,s_min,s_max,blocked_lo,blocked_hi,obstacle")),
      dir_(out_dir) {}

void RunArtifacts::write_guide_line(const GuideLine& line, double route_offset_m, const std::vector<Point2>& knots,
                                    double sample_step_m) {
  ++builds_;
  for (const auto& k : knots) knots_ << builds_ << ',' << csv_number(k.x) << ',' << csv_number(k.y) << '\n';
  knots_.flush();
  const double length = line.length();
  const int n = std::max(1, static_cast<int>(std::ceil(length / sample_step_m)));
  for (int i = 0; i <= n; ++i) {
    const double s = std::min(length, i * sample_step_m);
    const double route_s = route_offset_m + s;
    const GuidePoint p = line.evaluate(s);
    guide_ << builds_ << ',' << csv_number(route_s) << ',' << csv_number(p.x) << ',' << csv_number(p.y) << ','
           << csv_number(p.theta) << ',' << csv_number(p.kappa) << ',' << csv_number(p.dkappa) << '\n';
  }
  guide_.flush();
}

void RunArtifacts::write_plan(double t0_s, double route_offset_m, const PlanResult& plan) {
  for (const auto& p : plan.trajectory)
    plans_ << csv_number(t0_s) << ',' << csv_number(t0_s + p.t) << ',' << csv_number(route_offset_m + p.s) << ','
           << csv_number(p.v) << ',' << csv_number(p.a) << ',' << csv_number(p.jerk) << '\n';
  plans_.flush();
}

void RunArtifacts::write_path_time(double t0_s, double route_offset_m, const PathTimeGraph& graph) {
  const int n = static_cast<int>(graph.s_min.size());
  for (int i = 0; i < n; ++i) {
    const double t = t0_s + (graph.grid.time(i) - graph.grid.t0_s);
    const double lo = bound(graph.s_min[i]);
    const double hi = bound(graph.s_max[i]);
    const auto shift = [&](double v) { return std::isfinite(v) ? v + route_offset_m : v; };
    bool any = false;
    for (const auto& region : graph.blocked) {
      if (region.time_index != i) continue;
      any = true;
      const std::string& id = region.obstacle >= 0 && region.obstacle < static_cast<int>(graph.decisions.size())
                                  ? graph.decisions[region.obstacle].id
                                  : std::string();
      path_time_ << csv_number(t0_s) << ',' << csv_number(t) << ',' << csv_number(shift(lo)) << ','
                 << csv_number(shift(hi)) << ',' << csv_number(route_offset_m + region.s_lo) << ','
                 << csv_number(route_offset_m + region.s_hi) << ',' << id << '\n';
    }
    if (!any)
      path_time_ << csv_number(t0_s) << ',' << csv_number(t) << ',' << csv_number(shift(lo)) << ','
                 << csv_number(shift(hi)) << ",inf,-inf,\n";
  }
  path_time_.flush();
}

}  // namespace inlane::sim
