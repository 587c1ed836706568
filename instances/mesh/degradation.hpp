// Imperfect priors: meshes derived from a true mesh the way image-to-3D generative models fail.
//
// The paper's failure cases compare planning on the ground-truth mesh with planning on the
// generated one. These three operations produce such "generated" priors from any true mesh, in a
// controlled and reproducible way (the same inputs and seed give the same bits), so the effect of
// each kind of error on the plan can be measured against the truth:
//
//   cut_away_part   a missing part: everything beyond a plane is removed. The plane is
//                   perpendicular to `direction` and placed so that it cuts off the given fraction
//                   of the mesh's extent along that direction (fraction 0.3 along +z removes the
//                   top 30% of the height). The extent, not a share of the vertices, decides,
//                   because vertex density differs between meshes and between parts of one mesh.
//                   Triangles that cross the plane are clipped exactly along it (new vertices on
//                   the crossing edges, shared between the two triangles of an edge, colours
//                   interpolated), so the kept part ends in a clean cut. The hole is left open: a
//                   generated mesh with a missing part has no surface there either.
//   add_surface_noise
//                   bumps: every vertex moves along its normal (the area-weighted mean of the
//                   normals of its triangles) by amplitude * u, u uniform in [-1, 1] from
//                   osvp::Random(seed), drawn vertex by vertex in order. The amplitude is in
//                   object units (the mesh's normalization radius: farthest vertex from the mean
//                   vertex), so the same amplitude means the same relative error on every mesh.
//                   The mesh is welded first (weld_and_clean) so that copies of a vertex move
//                   together and the surface does not crack. A vertex whose normals cancel (zero
//                   sum) does not move.
//   smooth_laplacian
//                   lost detail: `iterations` steps of uniform ("umbrella") Laplacian smoothing,
//                   v <- v + lambda * (mean of the neighbours - v), all vertices at once per step.
//                   Plain Laplacian smoothing is chosen over Taubin's volume-preserving variant on
//                   purpose: it shrinks thin parts (legs, handles, ears) fastest, so they thin out
//                   and retract, which is how a coarse generative model loses them; Taubin keeps
//                   such parts. The whole object shrinks a little too; the planner normalizes the
//                   prior anyway (farthest vertex at radius 1), so only the shape change matters.
//                   Boundary vertices (of open meshes) are smoothed like the others. On coarse
//                   meshes (a few thousand triangles) it collapses legs and trunks into spikes
//                   within 30 steps; for a blobby low-resolution prior use coarsen_by_voxels.
//   coarsen_by_voxels
//                   a low-resolution reconstruction: the normalized mesh is voxelized on a coarse
//                   grid (`cells` across [-1, 1], the planner's voxelizer), the solid is the
//                   surface voxels plus every cell they enclose (the complement of the empty cells
//                   a flood fill reaches from outside, OutsideRegion), and the new surface is the
//                   boundary of that union of cubes (two triangles per exposed cube face, oriented
//                   outwards), rounded by `smoothing_iterations` Laplacian steps and mapped back
//                   to the input's units. Many image-to-3D models extract their mesh from such a
//                   grid, and the result fails like them: parts thinner than a cell are thickened
//                   to a cell, gaps and holes narrower than a cell close, fine detail is gone.
//                   An open mesh whose shell does not enclose anything gives a thin blocky
//                   shell. Vertex colours are not carried over.
//
// Every function returns a valid TriangleMesh: finite coordinates, at least one triangle, welded
// (weld_and_clean: exact duplicates merged, zero-area triangles dropped). Vertex colours are kept.
// Bad parameters (a fraction outside [0, 1), a zero direction, a negative amplitude, ...) or a
// result with no triangle left throw InputError.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "instances/mesh/triangle_mesh.hpp"

namespace osvp {

TriangleMesh cut_away_part(const TriangleMesh& mesh, const Eigen::Vector3d& direction,
                           double extent_fraction);

TriangleMesh add_surface_noise(const TriangleMesh& mesh, double amplitude_object_units,
                               std::uint64_t seed);

TriangleMesh smooth_laplacian(const TriangleMesh& mesh, int iterations, double lambda = 0.5);

// `cells` in [2, kMaxCellsPerAxis].
TriangleMesh coarsen_by_voxels(const TriangleMesh& mesh, int cells, int smoothing_iterations = 3);

// A degradation as one string, for command lines and study files:
//   none                  the mesh unchanged
//   cut:AXIS:FRACTION     AXIS one of +x -x +y -y +z -z (or x y z for +), e.g. cut:+z:0.3
//   noise:AMPLITUDE:SEED  e.g. noise:0.02:7
//   smooth:ITERATIONS     lambda 0.5, e.g. smooth:30
//   coarse:CELLS          coarsen_by_voxels with 3 smoothing steps, e.g. coarse:16
// Several may be chained with ',' and are applied left to right: cut:+z:0.2,noise:0.01:1.
// Throws InputError naming the spec if it does not parse.
TriangleMesh degrade_mesh(const TriangleMesh& mesh, const std::string& spec);

// Area of the surface (sum of triangle areas), used by the tests and the degradation reports.
double surface_area(const TriangleMesh& mesh);

}  // namespace osvp
