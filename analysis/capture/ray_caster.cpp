#include "analysis/capture/ray_caster.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "analysis/capture/embree_scene.hpp"
#include "instances/base/error.hpp"

namespace osvp {
namespace {

constexpr int kBins = 16;
constexpr std::int32_t kMaxLeafTriangles = 4;
// Near-first traversal pushes at most one node per level, so this bounds its stack.
constexpr int kMaxDepth = 200;
constexpr double kBarycentricSlack = 1e-12;
constexpr auto kNoTriangle = std::numeric_limits<std::int32_t>::max();
// The far slab distance is widened by a few ulps (as in PBRT) so that rounding cannot make a ray
// miss the box of a triangle that it hits.
constexpr double kSlabWidening = 1 + 8 * std::numeric_limits<double>::epsilon();

struct Box {
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d high = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  void grow(const Eigen::Vector3d& p) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  void grow(const Box& b) {
    low = low.cwiseMin(b.low);
    high = high.cwiseMax(b.high);
  }
  [[nodiscard]] bool empty() const { return !(low.x() <= high.x()); }
  [[nodiscard]] double half_area() const {
    if (empty()) return 0;
    const Eigen::Vector3d e = high - low;
    return e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
  }
};

// Slab test of the ray against a box, within [0, t_max].
bool ray_meets_box(const Eigen::Vector3d& low, const Eigen::Vector3d& high,
                   const Eigen::Vector3d& origin, const Eigen::Vector3d& inverse, double t_max,
                   double& t_entry) {
  double t0 = 0, t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    double near = (low[a] - origin[a]) * inverse[a];
    double far = (high[a] - origin[a]) * inverse[a];
    if (near > far) std::swap(near, far);
    far *= kSlabWidening;
    t0 = near > t0 ? near : t0;
    t1 = far < t1 ? far : t1;
    if (t0 > t1) return false;
  }
  t_entry = t0;
  return true;
}

// 1 / d with zero components replaced by a tiny value of the same sign, so that the slab test
// never computes 0 * infinity.
Eigen::Vector3d safe_inverse(const Eigen::Vector3d& d) {
  Eigen::Vector3d inverse;
  for (int a = 0; a < 3; ++a) {
    const double c = std::abs(d[a]) < 1e-300 ? std::copysign(1e-300, d[a]) : d[a];
    inverse[a] = 1.0 / c;
  }
  return inverse;
}

}  // namespace

// Top-down binned SAH construction with an explicit work stack (no recursion depth limit).
class MeshRayCaster::Builder {
 public:
  explicit Builder(MeshRayCaster& caster) : c_(caster) {
    const auto n = caster.mesh_.triangles.size();
    boxes_.resize(n);
    centroids_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (auto v : caster.mesh_.triangles[i])
        boxes_[i].grow(caster.mesh_.vertices[static_cast<std::size_t>(v)]);
      centroids_[i] = 0.5 * (boxes_[i].low + boxes_[i].high);
    }
  }

  void build() {
    const auto n = static_cast<std::int32_t>(c_.mesh_.triangles.size());
    c_.order_.resize(static_cast<std::size_t>(n));
    for (std::int32_t i = 0; i < n; ++i) c_.order_[static_cast<std::size_t>(i)] = i;
    struct Work {
      std::int32_t begin, end, parent, depth;
      bool is_second;
    };
    std::vector<Work> stack{{0, n, -1, 0, false}};
    while (!stack.empty()) {
      const Work w = stack.back();
      stack.pop_back();
      const auto index = static_cast<std::int32_t>(c_.nodes_.size());
      if (w.is_second) c_.nodes_[static_cast<std::size_t>(w.parent)].first = index;
      Box bounds, centres;
      for (std::int32_t k = w.begin; k < w.end; ++k) {
        const auto t = static_cast<std::size_t>(c_.order_[static_cast<std::size_t>(k)]);
        bounds.grow(boxes_[t]);
        centres.grow(centroids_[t]);
      }
      c_.nodes_.push_back({bounds.low, bounds.high, w.begin, w.end - w.begin});
      if (w.end - w.begin <= kMaxLeafTriangles || w.depth >= kMaxDepth) continue;
      const std::int32_t mid = split(w.begin, w.end, centres);
      c_.nodes_.back().count = 0;
      stack.push_back({mid, w.end, index, w.depth + 1, true});
      stack.push_back({w.begin, mid, index, w.depth + 1, false});
    }
  }

 private:
  // Partitions [begin, end) at the cheapest of the bin borders; in the middle if all centroids
  // coincide.
  std::int32_t split(std::int32_t begin, std::int32_t end, const Box& centres) {
    double best_cost = std::numeric_limits<double>::infinity();
    int best_axis = -1, best_border = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const double extent = centres.high[axis] - centres.low[axis];
      if (!(extent > 0)) continue;
      std::array<Box, kBins> bin_box;
      std::array<std::int32_t, kBins> bin_count{};
      for (std::int32_t k = begin; k < end; ++k) {
        const auto t = static_cast<std::size_t>(c_.order_[static_cast<std::size_t>(k)]);
        const int b = bin_of(centroids_[t][axis], centres.low[axis], extent);
        bin_box[static_cast<std::size_t>(b)].grow(boxes_[t]);
        ++bin_count[static_cast<std::size_t>(b)];
      }
      // Cost of border b (bins < b left): area-weighted counts of both sides.
      std::array<double, kBins> left_cost{};
      Box left;
      std::int32_t left_n = 0;
      for (int b = 1; b < kBins; ++b) {
        left.grow(bin_box[static_cast<std::size_t>(b - 1)]);
        left_n += bin_count[static_cast<std::size_t>(b - 1)];
        left_cost[static_cast<std::size_t>(b)] = left.half_area() * left_n;
      }
      Box right;
      std::int32_t right_n = 0;
      for (int b = kBins - 1; b >= 1; --b) {
        right.grow(bin_box[static_cast<std::size_t>(b)]);
        right_n += bin_count[static_cast<std::size_t>(b)];
        if (right_n == 0 || right_n == end - begin) continue;
        const double cost = left_cost[static_cast<std::size_t>(b)] + right.half_area() * right_n;
        if (cost < best_cost) {
          best_cost = cost;
          best_axis = axis;
          best_border = b;
        }
      }
    }
    auto* first = c_.order_.data() + begin;
    auto* last = c_.order_.data() + end;
    if (best_axis < 0) return begin + (end - begin) / 2;
    const double low = centres.low[best_axis];
    const double extent = centres.high[best_axis] - low;
    auto* middle = std::partition(first, last, [&](std::int32_t t) {
      return bin_of(centroids_[static_cast<std::size_t>(t)][best_axis], low, extent) < best_border;
    });
    return static_cast<std::int32_t>(middle - c_.order_.data());
  }

  static int bin_of(double value, double low, double extent) {
    const int b = static_cast<int>((value - low) / extent * kBins);
    return std::clamp(b, 0, kBins - 1);
  }

  MeshRayCaster& c_;
  std::vector<Box> boxes_;
  std::vector<Eigen::Vector3d> centroids_;
};

MeshRayCaster::MeshRayCaster(TriangleMesh mesh, RayEngine engine)
    : mesh_(std::move(mesh)), engine_(engine) {
  if (mesh_.triangles.empty()) throw InputError("the mesh to render has no triangle");
  for (const auto& v : mesh_.vertices)
    if (!v.allFinite()) throw InputError("the mesh to render has a non-finite vertex");
  for (const auto& t : mesh_.triangles)
    for (const auto v : t)
      if (v < 0 || static_cast<std::size_t>(v) >= mesh_.vertices.size())
        throw InputError("the mesh to render has a triangle with a vertex index out of range");
  check_appearance(mesh_);
  triangles_.reserve(mesh_.triangles.size());
  for (const auto& t : mesh_.triangles) {
    const Eigen::Vector3d& a = mesh_.vertices[static_cast<std::size_t>(t[0])];
    triangles_.push_back({a, mesh_.vertices[static_cast<std::size_t>(t[1])] - a,
                          mesh_.vertices[static_cast<std::size_t>(t[2])] - a});
  }
  if (engine_ == RayEngine::kEmbree)
    embree_ = std::make_shared<const EmbreeScene>(mesh_);
  else
    Builder(*this).build();
}

bool MeshRayCaster::hit_triangle(std::int32_t index, const Eigen::Vector3d& origin,
                                 const Eigen::Vector3d& direction, RayHit& best) const {
  const Triangle& tri = triangles_[static_cast<std::size_t>(index)];
  const Eigen::Vector3d p = direction.cross(tri.ac);
  const double det = tri.ab.dot(p);
  if (det == 0) return false;  // parallel to the plane (or a degenerate triangle)
  const double inverse = 1.0 / det;
  const Eigen::Vector3d s = origin - tri.a;
  const double u = s.dot(p) * inverse;
  if (u < -kBarycentricSlack || u > 1 + kBarycentricSlack) return false;
  const Eigen::Vector3d q = s.cross(tri.ab);
  const double v = direction.dot(q) * inverse;
  if (v < -kBarycentricSlack || u + v > 1 + kBarycentricSlack) return false;
  const double t = tri.ac.dot(q) * inverse;
  if (!(t > 0) || t > best.t || (t == best.t && index > best.triangle)) return false;
  best = {t, index, u, v};
  return true;
}

std::optional<RayHit> MeshRayCaster::intersect(const Eigen::Vector3d& origin,
                                               const Eigen::Vector3d& direction,
                                               double t_max) const {
  if (embree_) return embree_->intersect(origin, direction, t_max);
  return intersect_own(origin, direction, t_max);
}

void MeshRayCaster::intersect_packet(const Eigen::Vector3d& origin,
                                     const Eigen::Vector3d* directions, int count,
                                     std::optional<RayHit>* hits) const {
  if (embree_) {
    embree_->intersect_packet(origin, directions, count, hits);
    return;
  }
  for (int k = 0; k < count; ++k)
    hits[k] = intersect_own(origin, directions[k], std::numeric_limits<double>::infinity());
}

std::optional<RayHit> MeshRayCaster::intersect_own(const Eigen::Vector3d& origin,
                                                   const Eigen::Vector3d& direction,
                                                   double t_max) const {
  RayHit best{t_max, kNoTriangle, 0, 0};
  const Eigen::Vector3d inverse = safe_inverse(direction);
  struct Pending {
    std::int32_t node;
    double entry;
  };
  std::array<Pending, kMaxDepth + 2> stack{};
  int top = 0;
  std::int32_t node = 0;
  double entry = 0;
  if (!ray_meets_box(nodes_[0].low, nodes_[0].high, origin, inverse, best.t, entry))
    return std::nullopt;
  while (true) {
    const Node& n = nodes_[static_cast<std::size_t>(node)];
    if (n.count > 0) {
      for (std::int32_t k = n.first; k < n.first + n.count; ++k)
        hit_triangle(order_[static_cast<std::size_t>(k)], origin, direction, best);
    } else {
      const std::int32_t a = node + 1, b = n.first;
      double ta = 0, tb = 0;
      const Node& na = nodes_[static_cast<std::size_t>(a)];
      const Node& nb = nodes_[static_cast<std::size_t>(b)];
      const bool hit_a = ray_meets_box(na.low, na.high, origin, inverse, best.t, ta);
      const bool hit_b = ray_meets_box(nb.low, nb.high, origin, inverse, best.t, tb);
      if (hit_a && hit_b) {
        const bool a_first = ta <= tb;
        stack[static_cast<std::size_t>(top++)] = a_first ? Pending{b, tb} : Pending{a, ta};
        node = a_first ? a : b;
        continue;
      }
      if (hit_a || hit_b) {
        node = hit_a ? a : b;
        continue;
      }
    }
    // Far children pushed earlier may lie beyond a hit found since.
    while (top > 0 && stack[static_cast<std::size_t>(top - 1)].entry > best.t) --top;
    if (top == 0) break;
    node = stack[static_cast<std::size_t>(--top)].node;
  }
  if (best.triangle == kNoTriangle) return std::nullopt;
  return best;
}

std::optional<RayHit> MeshRayCaster::intersect_brute_force(const Eigen::Vector3d& origin,
                                                           const Eigen::Vector3d& direction) const {
  RayHit best{std::numeric_limits<double>::infinity(), kNoTriangle, 0, 0};
  for (std::size_t i = 0; i < triangles_.size(); ++i)
    hit_triangle(static_cast<std::int32_t>(i), origin, direction, best);
  if (best.triangle == kNoTriangle) return std::nullopt;
  return best;
}

}  // namespace osvp
