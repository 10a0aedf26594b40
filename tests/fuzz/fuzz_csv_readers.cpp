// libFuzzer target: the knots and obstacles CSV readers (sim/io/) on arbitrary bytes.
// Either a one-line std::runtime_error (the CLI's exit 2), or values that keep the
// readers' promises: finite, within their ranges, a vehicle's times increasing.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "sim/io/knots_csv.hpp"
#include "sim/io/obstacles_csv.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

const std::string& scratch_path() {
  static const std::string path = "/tmp/inlane_fuzz_csv_" + std::to_string(getpid()) + ".csv";
  return path;
}

void check_message(const std::runtime_error& e) {
  const std::string what = e.what();
  INLANE_FUZZ_CHECK(!what.empty() && what.find('\n') == std::string::npos && what.size() < 1000,
                    "message not one short line: %zu chars", what.size());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  std::FILE* file = std::fopen(scratch_path().c_str(), "wb");
  if (file == nullptr) return 0;
  std::fwrite(bytes, 1, size, file);
  std::fclose(file);
  try {
    for (const inlane::Point2& p : inlane::sim::read_knots_csv(scratch_path()))
      INLANE_FUZZ_CHECK(std::abs(p.x) <= inlane::sim::kMaxKnotCoordinate_m && std::abs(p.y) <= inlane::sim::kMaxKnotCoordinate_m,
                        "knot (%g, %g)", p.x, p.y);
  } catch (const std::runtime_error& e) {
    check_message(e);
  }
  try {
    for (const inlane::PredictedVehicle& v : inlane::sim::read_obstacles_csv(scratch_path())) {
      INLANE_FUZZ_CHECK(!v.id.empty() && !v.poses.empty(), "vehicle without id or poses");
      INLANE_FUZZ_CHECK(v.length > 0 && v.length <= 100 && v.width > 0 && v.width <= 100, "size %g x %g", v.length, v.width);
      for (std::size_t k = 0; k < v.poses.size(); ++k) {
        const inlane::PredictedPose& p = v.poses[k];
        INLANE_FUZZ_CHECK(std::isfinite(p.t_s) && std::isfinite(p.x) && std::isfinite(p.y) && std::abs(p.heading) < 6.3,
                          "pose %zu of %s", k, v.id.c_str());
        INLANE_FUZZ_CHECK(k == 0 || p.t_s > v.poses[k - 1].t_s, "times not increasing for %s", v.id.c_str());
      }
    }
  } catch (const std::runtime_error& e) {
    check_message(e);
  }
  return 0;
}
