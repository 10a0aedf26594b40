#include "sim/io/steps_csv.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace inlane::sim {

std::string csv_number(double value) {
  if (std::isnan(value)) return "0";  // never reached from the loop; never write "nan"
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0.0) return "0";  // no "-0"
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

StepsCsvWriter::StepsCsvWriter(const std::string& path) : path_(path), out_(path, std::ios::trunc) {
  if (!out_) throw std::runtime_error(path + ": cannot open for writing");
  out_ << kStepsCsvHeader << '\n';
  out_.flush();
}

void StepsCsvWriter::write(const StepRow& r) {
  out_ << csv_number(r.t) << ',' << csv_number(r.s) << ',' << csv_number(r.x) << ',' << csv_number(r.y) << ','
       << csv_number(r.v) << ',' << csv_number(r.a) << ',' << csv_number(r.jerk) << ',' << csv_number(r.kappa)
       << ',' << csv_number(r.ac) << ',' << csv_number(r.ac_lane) << ',' << csv_number(r.speed_limit) << ',' << csv_number(r.v_envelope) << ','
       << csv_number(r.gap) << ',' << csv_number(r.ttc) << ',' << r.rung << ',' << csv_number(r.solve_ms) << ','
       << csv_number(r.solve_cpu_ms) << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error(path_ + ": write failed");
}

}  // namespace inlane::sim
