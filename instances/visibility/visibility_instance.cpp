#include "instances/visibility/visibility_instance.hpp"

#include "instances/base/number_format.hpp"
#include "instances/base/version.hpp"

namespace osvp {
namespace {

std::string vector_text(const Eigen::Vector3d& v) {
  return format_double(v.x()) + " " + format_double(v.y()) + " " + format_double(v.z());
}

Provenance provenance_of(const SurfaceVoxels& voxels, const ViewSpace& views,
                         const VisibilityOptions& options, const VisibilitySource& source) {
  Provenance p;
  p.emplace_back("generator", "osvp " + osvp_version() + " (" + osvp_git_commit() + ")");
  p.emplace_back("mesh", source.mesh);
  if (!source.mesh_digest.empty()) p.emplace_back("mesh_digest", source.mesh_digest);
  if (!source.mesh_rotation.isIdentity(0)) {
    std::string r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        r += (r.empty() ? "" : " ") + format_double(source.mesh_rotation(i, j));
    p.emplace_back("mesh_rotation", r + " (row-major, applied before normalization)");
  }
  p.emplace_back("normalization_centre", vector_text(source.centre));
  p.emplace_back("normalization_scale", format_double(source.scale));
  p.emplace_back("object_radius_m", format_double(source.object_radius_m));
  p.emplace_back("units", "object units (x object_radius_m for metres)");
  p.emplace_back("voxel_resolution", format_double(voxels.resolution));
  p.emplace_back("grid", std::to_string(source.grid));
  p.emplace_back("voxelization", source.voxelization);
  p.emplace_back("view_space", views.source);
  p.emplace_back("views", std::to_string(views.size()));
  p.emplace_back("view_radius", format_double(views.radius));
  p.emplace_back(
      "camera", std::to_string(options.camera.width) + "x" + std::to_string(options.camera.height) +
                    " fx " + format_double(options.camera.fx) + " fy " +
                    format_double(options.camera.fy) + " cx " + format_double(options.camera.cx) +
                    " cy " + format_double(options.camera.cy));
  p.emplace_back("max_range", format_double(options.max_range));
  p.emplace_back("visibility", source.visibility_method);
  p.emplace_back("rows", "surface voxels (element_positions), demand 0 if seen by no view");
  return p;
}

}  // namespace

std::vector<CameraPose> view_poses(const ViewSpace& views) {
  std::vector<CameraPose> poses;
  for (const auto& p : views.positions()) poses.push_back(look_at(p));
  return poses;
}

Instance make_visibility_instance(const std::string& name, const SurfaceVoxels& voxels,
                                  const ViewSpace& views, const std::vector<CameraPose>& poses,
                                  const Visibility& visibility, const VisibilityOptions& options,
                                  const VisibilitySource& source) {
  // Transpose "voxels seen by view" into "views that see voxel"; views are visited in order, so
  // each row comes out sorted.
  std::vector<std::vector<ColumnIndex>> rows(voxels.keys.size());
  for (std::size_t v = 0; v < visibility.seen_by_view.size(); ++v)
    for (std::int32_t voxel : visibility.seen_by_view[v])
      rows[static_cast<std::size_t>(voxel)].emplace_back(static_cast<std::int32_t>(v));
  Instance instance = make_unicost_instance(name, CoverageMatrix::from_rows(views.size(), rows));
  for (RowIndex i : index_range<RowIndex>(instance.num_rows()))
    instance.demand[i] = instance.matrix.row_size(i) > 0 ? 1 : 0;
  instance.view_positions = views.positions();
  for (const auto& pose : poses) instance.view_orientations.push_back(pose.orientation());
  instance.element_positions = voxels.centres;
  instance.provenance = provenance_of(voxels, views, options, source);
  normalize_and_validate(instance);
  return instance;
}

std::int32_t rows_seen_by_more_than(const Instance& instance, std::int32_t threshold) {
  std::int32_t n = 0;
  for (RowIndex i : index_range<RowIndex>(instance.num_rows()))
    n += instance.matrix.row_size(i) > threshold ? 1 : 0;
  return n;
}

}  // namespace osvp
