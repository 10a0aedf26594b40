// `inlane smooth`: Phase I offline, knots CSV -> guide-line samples CSV + JSON line.
#include <boost/program_options.hpp>
#include <iostream>
#include <string>

#include "sim/cli/commands.hpp"
#include "sim/jobs/smooth_job.hpp"

namespace inlane::cli {

namespace po = boost::program_options;

int smooth_command(int argc, char** argv) {
  po::options_description options(
      "usage: inlane smooth --knots FILE.csv --out SAMPLES.csv [options]\n\n"
      "Phase I: smooth a polyline (CSV with a header containing x and y) into a guide line\n"
      "of quintic spirals; writes samples (s,x,y,theta,kappa,dkappa) and prints one JSON line\n"
      "(solver, status, iterations, solve_ms, knots, length, max_deviation, max_abs_kappa).\n"
      "Exit 0 when a solver converged, 3 when the samples are of a non-converged line,\n"
      "1 on an internal error, 2 on bad options or input (an option's value,\n"
      "the knots file missing or malformed, --out not writable).\n\noptions");
  std::string knots_path;
  std::string out_path;
  double max_deviation_m = 0.1;
  double step_m = 0.5;
  double spacing_m = 0.0;
  std::string solver = "ipopt";
  options.add_options()
      ("help", "this text")
      ("knots", po::value(&knots_path)->value_name("FILE.csv"), "input points: CSV whose header contains x and y (m)")
      ("out", po::value(&out_path)->value_name("SAMPLES.csv"), "output samples, header s,x,y,theta,kappa,dkappa")
      ("max-deviation", po::value(&max_deviation_m)->default_value(0.1, "0.1")->value_name("M"),
       "largest distance of a knot from its input point (m)")
      ("spacing", po::value(&spacing_m)->value_name("M"),
       "resample the points to knots about M metres apart (corners kept); without it the points are the knots")
      ("step", po::value(&step_m)->default_value(0.5, "0.5")->value_name("M"), "sample spacing of the output (m)")
      ("solver", po::value(&solver)->default_value("ipopt")->value_name("ipopt|slsqp"),
       "ipopt (with SLSQP as fallback) or slsqp only");
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(options).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "inlane smooth: " << e.what() << " (see inlane smooth --help)\n";
    return 2;
  }
  if (vm.count("help")) {
    std::cout << options << '\n';
    return 0;
  }
  for (const char* required : {"knots", "out"}) {
    if (!vm.count(required)) {
      std::cerr << "inlane smooth: --" << required << " is required (see inlane smooth --help)\n";
      return 2;
    }
  }
  sim::SmoothJob job;
  job.knots_path = knots_path;
  job.out_path = out_path;
  job.max_deviation_m = max_deviation_m;
  job.step_m = step_m;
  if (vm.count("spacing")) job.spacing_m = spacing_m;
  if (solver == "ipopt") {
    job.solver = SmootherSolver::Ipopt;
  } else if (solver == "slsqp") {
    job.solver = SmootherSolver::Slsqp;
  } else {
    std::cerr << "inlane smooth: --solver: expected ipopt or slsqp, got '" << solver << "'\n";
    return 2;
  }
  try {
    const sim::SmoothJobReport report = sim::run_smooth_job(job);
    std::cout << report.summary_json << '\n';
    if (!report.result.ok()) {
      std::cerr << "inlane smooth: " << report.result.message << '\n';
      return 3;
    }
    return 0;
  } catch (const std::runtime_error& e) {
    // run_smooth_job throws only for its input: options, the knots file, the output file.
    std::cerr << "inlane smooth: " << e.what() << '\n';
    return 2;
  }
}

}  // namespace inlane::cli
