#include "planner/speed/speed_presets.hpp"

#include "planner/speed/speed_limits.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace inlane {

const char* to_string(SpeedPreset preset) {
  switch (preset) {
    case SpeedPreset::Comfort: return "comfort";
    case SpeedPreset::Sport: return "sport";
  }
  return "unknown";
}

std::optional<SpeedPreset> parse_speed_preset(const std::string& name) {
  if (name == "comfort") return SpeedPreset::Comfort;
  if (name == "sport") return SpeedPreset::Sport;
  return std::nullopt;
}

SpeedWeights preset_weights(SpeedPreset preset) {
  SpeedWeights w;
  switch (preset) {
    case SpeedPreset::Comfort:
      // Acceleration, jerk and lateral acceleration cost as much as lost speed: brakes
      // early and gently before the bend and accelerates gracefully out of it.
      w.accel = 1.0;
      w.jerk = 1.0;
      w.centripetal = 1.0;
      w.ref_speed = 0.007;  // 121.2 m in 18 s on the paper's U-turn (paper: 121.83 m)
      break;
    case SpeedPreset::Sport:
      // Lost speed dominates: uses the acceleration bounds to cover more ground. The
      // comfort terms at a tenth of lost speed's weight: the paper's 15 s row moves by
      // 3 cm (127.73 m; 127.76 m at 0.01), and closed-loop replans, less degenerate, need
      // fewer interior-point iterations (speed_bench BM_IpoptClosedLoopReplanSport: mean
      // 8.2 -> 6.6, max 15 -> 12).
      w.accel = 0.1;
      w.jerk = 0.1;
      w.centripetal = 0.1;
      w.ref_speed = 1.0;
      break;
  }
  return w;
}

std::string apply_weight_overrides(const std::string& overrides, SpeedWeights& weights) {
  std::istringstream list(overrides);
  std::string item;
  while (std::getline(list, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos) return "weight override '" + item + "' is not key=value";
    const std::string key = item.substr(0, eq);
    const std::string text = item.substr(eq + 1);
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(value) || value < 0.0)
      return "weight '" + key + "' needs a finite number >= 0, got '" + text + "'";
    if (key == "accel") weights.accel = value;
    else if (key == "jerk") weights.jerk = value;
    else if (key == "centripetal") weights.centripetal = value;
    else if (key == "ref_speed") weights.ref_speed = value;
    else if (key == "end_s") weights.end_s = value;
    else if (key == "end_v") weights.end_v = value;
    else if (key == "end_a") weights.end_a = value;
    else return "unknown weight '" + key + "' (expected accel, jerk, centripetal, ref_speed, end_s, end_v, end_a)";
  }
  return {};
}

std::string validate_weights(const SpeedWeights& w) {
  const std::pair<const char*, double> all[] = {
      {"accel", w.accel}, {"jerk", w.jerk}, {"centripetal", w.centripetal}, {"ref_speed", w.ref_speed},
      {"end_s", w.end_s}, {"end_v", w.end_v}, {"end_a", w.end_a}};
  for (const auto& [name, value] : all)
    if (!std::isfinite(value) || value < 0.0 || value > kMaxLimitMagnitude)
      return std::string("weights.") + name + " must be finite, >= 0 and at most 1e9, got " + std::to_string(value);
  return {};
}

}  // namespace inlane
