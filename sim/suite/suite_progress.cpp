#include "sim/suite/suite_progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace inlane::sim {
namespace {

std::string clock_text(double seconds) {
  const int whole = static_cast<int>(seconds);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%d:%02d", whole / 60, whole % 60);
  return buffer;
}

int terminal_columns() {
  winsize size{};
  if (ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 20) return size.ws_col;
  return 100;
}

}  // namespace

SuiteProgress::SuiteProgress(std::ostream& out, bool terminal, std::size_t total, int jobs)
    : out_(out), terminal_(terminal), total_(total) {
  out_ << "suite: " << total << " runs, " << jobs << " at once\n" << std::flush;
}

std::string SuiteProgress::bar() const {
  constexpr std::size_t kWidth = 30;
  const std::size_t filled = total_ == 0 ? kWidth : kWidth * done_ / total_;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return "[" + std::string(filled, '#') + std::string(kWidth - filled, '.') + "] " + std::to_string(done_) + "/" +
         std::to_string(total_) + " " + clock_text(elapsed);
}

void SuiteProgress::redraw() {
  std::string line = bar();
  if (!running_.empty()) {
    line += " running: ";
    for (std::size_t i = 0; i < running_.size(); ++i) line += (i ? ", " : "") + running_[i];
  }
  const std::size_t width = static_cast<std::size_t>(terminal_columns() - 1);
  if (line.size() > width) line = line.substr(0, width - 3) + "...";
  out_ << "\r\033[K" << line << std::flush;
}

void SuiteProgress::started(const std::string& label) {
  running_.push_back(label);
  if (terminal_) redraw();
}

void SuiteProgress::finished(const std::string& label, double wall_s, const std::string& note) {
  running_.erase(std::remove(running_.begin(), running_.end(), label), running_.end());
  ++done_;
  const std::string what = label + " " + (note.empty() ? "done" : "FAILED (" + note + ")") + " in " +
                           clock_text(wall_s);
  if (terminal_) {
    if (!note.empty()) out_ << "\r\033[K" << what << '\n';  // failures stay on screen
    redraw();
    return;
  }
  out_ << bar() << ' ' << what;
  if (!running_.empty()) {
    out_ << "; running: ";
    for (std::size_t i = 0; i < running_.size(); ++i) out_ << (i ? ", " : "") << running_[i];
  }
  out_ << '\n' << std::flush;
}

void SuiteProgress::close() {
  if (terminal_) {
    running_.clear();
    redraw();
    out_ << '\n';
  }
  out_ << std::flush;
}

}  // namespace inlane::sim
