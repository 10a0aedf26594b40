#pragma once
// Objective weights of Phase II (paper, "Complete Optimization Formulation") and the two
// named driving styles of its Fig. 4. Every weight can be overridden after picking one.
#include <optional>
#include <string>
#include <vector>

namespace inlane {

struct SpeedWeights {
  double accel = 1.0;         // w_a   * sum a_i^2
  double jerk = 1.0;          // w_j   * sum jerk_i^2
  double centripetal = 1.0;   // w_c   * sum (v_i^2 kappa(s_i))^2  (the paper's term, squared)
  double ref_speed = 1.0;     // w_v   * sum (v_i - v_ref)^2
  double end_s = 1000.0;      // w_s,task * (s_end - s_task)^2  (stop task only)
  double end_v = 1.0;         // w_v,task * (v_end - v_task)^2  (v_ref when cruising)
  double end_a = 1.0;         // w_a,task * (a_end - a_task)^2
};

enum class SpeedPreset { Comfort, Sport };

const char* to_string(SpeedPreset preset);
std::optional<SpeedPreset> parse_speed_preset(const std::string& name);
SpeedWeights preset_weights(SpeedPreset preset);

// "accel=2,jerk=0.5" -> weights changed in place. Returns an error naming the key or
// value that is wrong, or an empty string.
std::string apply_weight_overrides(const std::string& overrides, SpeedWeights& weights);

// Empty when usable; otherwise one line naming the field.
std::string validate_weights(const SpeedWeights& weights);

}  // namespace inlane
