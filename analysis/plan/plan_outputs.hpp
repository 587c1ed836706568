// What `osvp plan` writes, all into one directory that appears complete or not at all:
//   plan.json        views in visiting order (position, quaternion, 4x4 camera-to-world, leg
//                    costs in object units and metres), beta and every probe, solver status,
//                    bound and gap, the time of each stage, all parameters, seed and versions;
//   transforms.json  nerfstudio / Instant-NGP cameras (intrinsics, one frame per view in order);
//   views.ply        all candidates (grey), the start (red) and the planned views (blue);
//   path.ply         the path as a polyline of waypoints;
//   prior.bt         the prior's voxels as an OctoMap for octovis;
//   plan.svg         a picture: voxels, candidates, numbered views and the path, from above and
//                    from the side;
//   poses.yaml       with an object pose only: the views and waypoints in the robot base frame
//                    (analysis/plan/robot_frame.hpp).
// PLY and transforms.json are in object units (x object_radius_m for metres).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "analysis/plan/planner.hpp"
#include "instances/base/output_directory.hpp"

namespace osvp {

nlohmann::ordered_json plan_to_json(const PlanResult& plan);
std::string plan_picture_svg(const PlanResult& plan);
std::string views_ply(const PlanResult& plan);
std::string path_ply(const PlanResult& plan);
// Needs options.object_pose.
std::string plan_poses_yaml(const PlanResult& plan);

// Writes every output into `directory` (an OutputDirectory: new, empty or osvp's; only osvp's
// files are replaced). The second form writes into a directory claimed before planning.
void write_plan_outputs(const PlanResult& plan, const std::string& directory);
void write_plan_outputs(const PlanResult& plan, OutputDirectory& directory);

}  // namespace osvp
