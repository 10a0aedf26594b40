#pragma once
// The suite's progress on stderr while runs go on in parallel: how many are done of
// how many, and which are running now. On a terminal one line redrawn in place; in a
// log (CI) one plain line per finished run, so the log reads as a list.
#include <cstddef>
#include <chrono>
#include <ostream>
#include <string>
#include <vector>

namespace inlane::sim {

class SuiteProgress {
 public:
  SuiteProgress(std::ostream& out, bool terminal, std::size_t total, int jobs);
  void started(const std::string& label);
  // note: empty when the run completed, else why not (printed in both modes).
  void finished(const std::string& label, double wall_s, const std::string& note);
  void close();  // the last line: everything done, total wall time

 private:
  void redraw();
  std::string bar() const;
  std::ostream& out_;
  bool terminal_;
  std::size_t total_, done_ = 0;
  std::vector<std::string> running_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace inlane::sim
