#include "sim/control/replan_snapshot_hook.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "sim/io/replan_snapshot.hpp"

namespace inlane::sim {

namespace {
// Read once: the hook sits in every vehicle's step, the environment does not change.
struct SnapshotRequest {
  const char* path = std::getenv("INLANE_REPLAN_SNAPSHOT");
  const char* at = std::getenv("INLANE_REPLAN_SNAPSHOT_AT");
  const char* id = std::getenv("INLANE_REPLAN_SNAPSHOT_ID");
};
}  // namespace

void maybe_snapshot_replan(const std::string& vehicle_id, double time_s, const SpeedPlanner& planner,
                           const SpeedPlannerInput& input, double elapsed_s) {
  static const SnapshotRequest request;
  const char *path = request.path, *at = request.at, *id = request.id;
  if (!path || !at) return;
  if (id && vehicle_id != id) return;
  if (std::abs(time_s - std::atof(at)) > 1e-3) return;  // SUMO times are whole milliseconds
  std::filesystem::path out(path);
  if (!id) out = out.parent_path() / (out.stem().string() + "-" + vehicle_id + out.extension().string());
  write_replan_snapshot(out.string(), take_replan_snapshot(planner, input, elapsed_s));
}

}  // namespace inlane::sim
