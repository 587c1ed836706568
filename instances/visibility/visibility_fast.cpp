#include "instances/visibility/visibility_fast.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <system_error>
#include <thread>

namespace osvp {
namespace {

// OcTreeBaseImpl::keyToCoord(key) as point3d stores it.
float cell_centre(std::int32_t key, double resolution) {
  return static_cast<float>((static_cast<double>(key - kOctomapKeyOffset) + 0.5) * resolution);
}

// point3d::normalized(): the squared norm in float, its root in double, division by the float root.
Float3 normalized_like_octomap(const Float3& d) {
  const float squared = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const double length = std::sqrt(static_cast<double>(squared));
  Float3 out = d;
  if (length > 0) {
    const auto f = static_cast<float>(length);
    for (auto& c : out) c /= f;
  }
  return out;
}

// castRay's traversal state: the current cell, the step direction and the ray parameters at
// which the ray crosses the next cell border on each axis.
struct RayState {
  std::array<std::int32_t, 3> key{};
  int step[3] = {0, 0, 0};
  double t_max[3] = {0, 0, 0};
  double t_delta[3] = {0, 0, 0};
};

// castRay's choice of the next axis: the smallest tMax; on a tie the higher axis.
int next_axis(const double t_max[3]) {
  if (t_max[0] < t_max[1]) return t_max[0] < t_max[2] ? 0 : 2;
  return t_max[1] < t_max[2] ? 1 : 2;
}

// That choice as a strict total order on events (tMax value, axis).
bool comes_before(double v1, int a1, double v2, int a2) {
  return v1 < v2 || (v1 == v2 && a1 > a2);
}

class GridRayCaster {
 public:
  GridRayCaster(const OccupancyGrid& grid, double resolution, double max_range)
      : grid_(grid), resolution_(resolution), max_range_(max_range) {
    const auto& low = grid.low_key();
    const auto& dims = grid.dims();
    for (int a = 0; a < 3; ++a) {
      low_[a] = low[a];
      high_[a] = low[a] + dims[a] - 1;
    }
    stride_[0] = static_cast<std::int64_t>(dims[1]) * dims[2];
    stride_[1] = dims[2];
    stride_[2] = 1;
    // A cell entered at ray parameter t has its centre within t + (half its diagonal) of the
    // origin; below this t the range test cannot fail, whatever the float rounding (its error
    // is ~1e-6 of the range, the margin 1e-4 of a unit).
    exact_range_from_t_ = max_range > 0.0 ? max_range - 0.5 * std::sqrt(3.0) * resolution - 1e-4
                                          : std::numeric_limits<double>::infinity();
  }

  bool cast(const Float3& origin, const Float3& direction, std::array<std::int32_t, 3>& hit) const {
    RayState ray;
    if (!start(origin, direction, ray)) return false;
    hit = ray.key;
    if (grid_.occupied(ray.key[0], ray.key[1], ray.key[2]))
      return true;  // castRay tests the origin first
    if (ray.step[0] == 0 && ray.step[1] == 0 && ray.step[2] == 0) return false;
    for (int a = 0; a < 3; ++a)
      if (never_enters(a, ray.key[a], ray.step[a])) return false;
    if (!starts_at_cell_centre(origin, ray.key)) return march_like_castray(origin, ray, hit);
    switch (skip_to_box(ray)) {
      case Skip::kMissesBox:
        return false;
      case Skip::kAtEntry:
        // castRay's two tests for the cell where the ray enters the box, reached after the skipped
        // cells: those are empty and, by monotonicity, no farther from the origin.
        if (exceeds_range(origin, ray.key)) return false;
        if (grid_.occupied(ray.key[0], ray.key[1], ray.key[2])) {
          hit = ray.key;
          return true;
        }
        break;
      case Skip::kInside:
        break;
    }
    return march_inside_box(origin, ray, hit);
  }

 private:
  enum class Skip { kInside, kAtEntry, kMissesBox };

  // castRay's initialization: the origin's key (false if out of the key range), the direction
  // normalized as point3d::normalized() does, and tMax / tDelta in double.
  bool start(const Float3& origin, const Float3& direction_in, RayState& ray) const {
    const double factor = 1.0 / resolution_;
    for (int a = 0; a < 3; ++a) {
      const int scaled =
          static_cast<int>(std::floor(factor * static_cast<double>(origin[a]))) + kOctomapKeyOffset;
      if (scaled < 0 || scaled >= 2 * kOctomapKeyOffset) return false;
      ray.key[a] = scaled;
    }
    const Float3 direction = normalized_like_octomap(direction_in);
    for (int a = 0; a < 3; ++a) {
      ray.step[a] = direction[a] > 0.0 ? 1 : (direction[a] < 0.0 ? -1 : 0);
      if (ray.step[a] != 0) {
        double border = (static_cast<double>(ray.key[a] - kOctomapKeyOffset) + 0.5) * resolution_;
        border += static_cast<double>(ray.step[a] * resolution_ * 0.5);
        ray.t_max[a] =
            (border - static_cast<double>(origin[a])) / static_cast<double>(direction[a]);
        ray.t_delta[a] = resolution_ / std::fabs(direction[a]);
      } else {
        ray.t_max[a] = std::numeric_limits<double>::max();
        ray.t_delta[a] = std::numeric_limits<double>::max();
      }
    }
    return true;
  }

  // castRay's range test for a cell: float centre minus float origin, squared in float, the three
  // terms summed in double in axis order.
  [[nodiscard]] bool exceeds_range(const Float3& origin,
                                   const std::array<std::int32_t, 3>& key) const {
    if (!(max_range_ > 0.0)) return false;
    double distance_sq = 0.0;
    for (int a = 0; a < 3; ++a) {
      const float diff = cell_centre(key[a], resolution_) - origin[a];
      distance_sq += diff * diff;
    }
    return distance_sq > max_range_ * max_range_;
  }

  // The literal castRay loop, for rays whose origin is not a cell centre.
  bool march_like_castray(const Float3& origin, RayState& ray,
                          std::array<std::int32_t, 3>& hit) const {
    while (true) {
      const int dim = next_axis(ray.t_max);
      if ((ray.step[dim] < 0 && ray.key[dim] == 0) ||
          (ray.step[dim] > 0 && ray.key[dim] == 2 * kOctomapKeyOffset - 1))
        return false;
      ray.key[dim] += ray.step[dim];
      ray.t_max[dim] += ray.t_delta[dim];
      if (exceeds_range(origin, ray.key)) return false;
      if (never_enters(dim, ray.key[dim], ray.step[dim])) return false;
      if (grid_.occupied(ray.key[0], ray.key[1], ray.key[2])) {
        hit = ray.key;
        return true;
      }
    }
  }

  // The castRay loop from a cell inside the box: every cell is in the box until the ray leaves it
  // for good (each axis moves monotonically), so occupancy is a bit at an incrementally updated
  // index, and the range test is only evaluated once the cells can be near the range. The axis
  // choice (next_axis, written out) feeds selects instead of branches: it is unpredictable, and
  // adding 0.0 or 0 to the axes not chosen leaves them bit-identical.
  bool march_inside_box(const Float3& origin, RayState& ray,
                        std::array<std::int32_t, 3>& hit) const {
    std::int64_t index = grid_.index_of(ray.key[0], ray.key[1], ray.key[2]);
    const std::int64_t m0 = ray.step[0] * stride_[0], m1 = ray.step[1] * stride_[1],
                       m2 = ray.step[2] * stride_[2];
    double t0 = ray.t_max[0], t1 = ray.t_max[1], t2 = ray.t_max[2];
    const double d0 = ray.t_delta[0], d1 = ray.t_delta[1], d2 = ray.t_delta[2];
    std::int32_t k0 = ray.key[0], k1 = ray.key[1], k2 = ray.key[2];
    const int s0 = ray.step[0], s1 = ray.step[1], s2 = ray.step[2];
    while (true) {
      const bool c01 = t0 < t1;
      const double m01 = c01 ? t0 : t1;
      const bool c2 = !(m01 < t2);
      const bool is0 = c01 && !c2, is1 = !c01 && !c2;
      const double t_enter = c2 ? t2 : m01;
      t0 += is0 ? d0 : 0.0;
      t1 += is1 ? d1 : 0.0;
      t2 += c2 ? d2 : 0.0;
      k0 += is0 ? s0 : 0;
      k1 += is1 ? s1 : 0;
      k2 += c2 ? s2 : 0;
      index += is0 ? m0 : (is1 ? m1 : m2);
      if (static_cast<std::uint32_t>(k0 - low_[0]) >
              static_cast<std::uint32_t>(high_[0] - low_[0]) ||
          static_cast<std::uint32_t>(k1 - low_[1]) >
              static_cast<std::uint32_t>(high_[1] - low_[1]) ||
          static_cast<std::uint32_t>(k2 - low_[2]) > static_cast<std::uint32_t>(high_[2] - low_[2]))
        return false;
      if (t_enter >= exact_range_from_t_ && exceeds_range(origin, {k0, k1, k2})) return false;
      if (grid_.occupied_index(index)) {
        hit = {k0, k1, k2};
        return true;
      }
    }
  }

  // True if the origin is exactly the float centre of its cell on every axis (the protocol snaps
  // it there). Then each axis' distance term |centre(k) - origin| is zero at the start and grows
  // with every step, and since float and double rounding are monotone, castRay's computed squared
  // distance never decreases along the ray: a cell that passes the range test proves that all
  // cells before it passed too.
  [[nodiscard]] bool starts_at_cell_centre(const Float3& origin,
                                           const std::array<std::int32_t, 3>& key) const {
    for (int a = 0; a < 3; ++a)
      if (cell_centre(key[a], resolution_) != origin[a]) return false;
    return true;
  }

  // The traversal is the merge of the three per-axis event sequences tMax_0 < tMax_0 + tDelta <
  // ... (repeated additions) in the order comes_before. The cell where the ray enters the box
  // follows the latest of the per-axis "enter the range" events E; by then every other axis has
  // processed exactly its events that come before E. This jumps there with a few additions per
  // axis instead of one unpredictable branch per cell, with bit-identical keys and tMax values.
  // (Keys cannot overflow on the way: the box lies well inside the key range.)
  Skip skip_to_box(RayState& ray) const {
    int needed[3] = {0, 0, 0};         // events until the axis is in range
    double last_value[3] = {0, 0, 0};  // value of that last event
    int entry_axis = -1;
    for (int a = 0; a < 3; ++a) {
      if (ray.step[a] == 0) continue;
      needed[a] =
          ray.step[a] > 0 ? std::max(0, low_[a] - ray.key[a]) : std::max(0, ray.key[a] - high_[a]);
      if (needed[a] == 0) continue;
      double v = ray.t_max[a];
      for (int k = 1; k < needed[a]; ++k) v += ray.t_delta[a];
      last_value[a] = v;
      if (entry_axis < 0 || comes_before(last_value[entry_axis], entry_axis, v, a)) entry_axis = a;
    }
    if (entry_axis < 0) return Skip::kInside;
    const double entry_value = last_value[entry_axis];
    for (int a = 0; a < 3; ++a) {
      if (ray.step[a] == 0) continue;
      int taken = 0;
      double v = ray.t_max[a];
      if (needed[a] > 0) {  // its first needed events all come no later than the entry event
        taken = needed[a];
        v = last_value[a] + ray.t_delta[a];
      }
      if (a != entry_axis) {
        while (comes_before(v, a, entry_value, entry_axis)) {
          v += ray.t_delta[a];
          ++taken;
        }
      }
      ray.key[a] += ray.step[a] * taken;
      ray.t_max[a] = v;
      if (ray.key[a] < low_[a] || ray.key[a] > high_[a])
        return Skip::kMissesBox;  // passed the box on axis a
    }
    return Skip::kAtEntry;
  }

  // Outside the box on axis a and not moving towards it: no occupied cell lies ahead.
  [[nodiscard]] bool never_enters(int a, std::int32_t k, int s) const {
    return (k < low_[a] && s <= 0) || (k > high_[a] && s >= 0);
  }

  const OccupancyGrid& grid_;
  double resolution_;
  double max_range_;
  double exact_range_from_t_;
  std::int32_t low_[3]{}, high_[3]{};
  std::int64_t stride_[3]{};
};

std::vector<std::int32_t> visible_from(const GridRayCaster& caster, const OccupancyGrid& grid,
                                       const std::vector<std::int32_t>& voxel_of_cell,
                                       const SurfaceVoxels& voxels, const CameraPose& pose,
                                       const VisibilityOptions& options, std::vector<char>& mark) {
  const ViewRays rays = make_view_rays(voxels, pose, options);
  std::vector<std::int32_t> seen;
  std::array<std::int32_t, 3> key{};
  for (const auto& d : rays.directions) {
    if (!caster.cast(rays.origin, d, key)) continue;
    const std::int32_t voxel =
        voxel_of_cell[static_cast<std::size_t>(grid.index_of(key[0], key[1], key[2]))];
    if (!mark[static_cast<std::size_t>(voxel)]) {
      mark[static_cast<std::size_t>(voxel)] = 1;
      seen.push_back(voxel);
    }
  }
  for (std::int32_t v : seen) mark[static_cast<std::size_t>(v)] = 0;
  std::sort(seen.begin(), seen.end());
  return seen;
}

}  // namespace

bool cast_ray_on_grid(const OccupancyGrid& grid, double resolution, const Float3& origin,
                      const Float3& direction, double max_range, std::array<std::int32_t, 3>& hit) {
  return GridRayCaster(grid, resolution, max_range).cast(origin, direction, hit);
}

Visibility compute_visibility_fast(const SurfaceVoxels& voxels,
                                   const std::vector<CameraPose>& views,
                                   const VisibilityOptions& options) {
  const OccupancyGrid grid(voxels);
  std::vector<std::int32_t> voxel_of_cell(static_cast<std::size_t>(grid.num_cells()), -1);
  for (std::int32_t i = 0; i < voxels.size(); ++i) {
    const auto& k = voxels.keys[static_cast<std::size_t>(i)];
    voxel_of_cell[static_cast<std::size_t>(grid.index_of(k[0], k[1], k[2]))] = i;
  }
  const GridRayCaster caster(grid, voxels.resolution, options.max_range);
  Visibility out;
  out.seen_by_view.resize(views.size());
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(views.size());
  const auto work = [&] {
    std::vector<char> mark(voxels.keys.size(), 0);
    for (std::size_t v = next++; v < views.size(); v = next++) {
      try {
        throw_if_interrupted(options.interrupt);
        out.seen_by_view[v] =
            visible_from(caster, grid, voxel_of_cell, voxels, views[v], options, mark);
      } catch (...) {
        errors[v] = std::current_exception();
      }
    }
  };
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const auto threads = static_cast<std::size_t>(std::min<std::size_t>(
      options.threads > 0 ? static_cast<std::size_t>(options.threads) : hardware, views.size()));
  std::vector<std::thread> pool;
  try {
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  } catch (const std::system_error& e) {
    // Out of threads or memory (a low ulimit): stop the started ones and say so, rather than let
    // the joinable threads' destructors abort the process.
    next = views.size();
    for (auto& t : pool) t.join();
    throw InputError("cannot start " + std::to_string(threads) + " visibility threads (" +
                     e.what() + "); use fewer --threads");
  }
  work();
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return out;
}

}  // namespace osvp
