#pragma once
// steps.csv: one row per SUMO step, flushed as it grows so that a run that fails keeps
// every row so far.
#include <fstream>
#include <string>

#include "sim/io/step_row.hpp"

namespace inlane::sim {

class StepsCsvWriter {
 public:
  explicit StepsCsvWriter(const std::string& path);  // writes the header; throws on failure
  void write(const StepRow& row);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
};

// A number as CSV text: shortest round-trip-ish form, "inf"/"-inf" for infinities.
std::string csv_number(double value);

}  // namespace inlane::sim
