# Stage 1: from a mesh (or a benchmark file) to a set-covering instance.
add_library(osvp_instances STATIC
  base/atomic_file.cpp
  base/child_process.cpp
  base/output_directory.cpp
  base/error.cpp
  base/sha256.cpp
  base/text_reader.cpp
  base/version.cpp
  conflict_graph.cpp
  instance.cpp
  selection_check.cpp
  formats/instance_io.cpp
  formats/known_optima.cpp
  formats/matrix_market.cpp
  formats/mps_lp_format.cpp
  formats/native_format.cpp
  formats/orlib_format.cpp
  formats/read_limits.cpp
  mesh/builtin_shapes.cpp
  mesh/degradation.cpp
  mesh/mesh_file_guard.cpp
  mesh/mesh_loader.cpp
  mesh/normalization.cpp
  mesh/texture_image.cpp
  mesh/triangle_mesh.cpp
  voxels/occupancy_grid.cpp
  voxels/shell_closure.cpp
  voxels/surface_voxels.cpp
  views/camera.cpp
  views/view_space.cpp
  visibility/instance_builder.cpp
  visibility/visibility_fast.cpp
  visibility/visibility_instance.cpp
  visibility/visibility_rays.cpp
  visibility/visibility_reference.cpp
)
target_compile_definitions(osvp_instances PRIVATE OSVP_VERSION="${PROJECT_VERSION}")
add_dependencies(osvp_instances osvp_git_commit)
target_include_directories(osvp_instances PRIVATE ${CHOLMOD_INCLUDE_DIR} ${OSVP_GENERATED_DIR})
target_link_libraries(osvp_instances PUBLIC Eigen3::Eigen PRIVATE ${CHOLMOD_LIBRARY})
# The visibility stage (mesh -> voxels -> views -> visibility): assimp, OctoMap, NLopt, threads.
target_link_libraries(osvp_instances PUBLIC octomap octomath PRIVATE assimp::assimp NLopt::nlopt PNG::PNG PkgConfig::STB Threads::Threads)
# Generator of the shipped Tammes view sets (views/tammes_table.inc); not run by the build.
add_executable(osvp_tammes_table views/tammes_table_main.cpp)
target_link_libraries(osvp_tammes_table PRIVATE osvp_instances)
