#include "sim/control/vehicle_selection.hpp"

#include <algorithm>
#include <cstdint>

namespace inlane::sim {

double penetration_draw(const std::string& vehicle_id, unsigned seed) {
  // FNV-1a over the seed's bytes and the id, then a final mix (splitmix64) so that ids
  // that differ in one character spread over the whole interval.
  std::uint64_t h = 14695981039346656037ull;
  const auto mix_byte = [&h](unsigned char c) {
    h ^= c;
    h *= 1099511628211ull;
  };
  for (int i = 0; i < 4; ++i) mix_byte(static_cast<unsigned char>(seed >> (8 * i)));
  for (const char c : vehicle_id) mix_byte(static_cast<unsigned char>(c));
  h += 0x9e3779b97f4a7c15ull;
  h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
  h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
  h ^= h >> 31;
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);  // 53 bits -> [0, 1)
}

bool is_selected(const inlane::VehicleSelection& selection, const std::string& vehicle_id, const std::string& vtype) {
  const auto listed = [](const std::vector<std::string>& list, const std::string& value) {
    return std::find(list.begin(), list.end(), value) != list.end();
  };
  if (listed(selection.ids, vehicle_id) || listed(selection.vtypes, vtype)) return true;
  return selection.penetration > 0.0 && penetration_draw(vehicle_id, selection.seed) < selection.penetration;
}

}  // namespace inlane::sim
