#include "analysis/evaluation/radiance_field_kernels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace osvp::radiance_detail {
namespace {

struct Cell {
  std::int32_t base = 0;   // lowest vertex
  std::int32_t index = 0;  // cell index (occupancy)
  std::int32_t z = 0;
  float u[3] = {0, 0, 0};
};

Cell locate(const Grid& grid, const Eigen::Vector3f& p) {
  const int r = grid.resolution;
  const float inverse = 1.0f / grid.spacing();
  int i[3];
  Cell cell;
  for (int a = 0; a < 3; ++a) {
    const float g = (p[a] + grid.bound) * inverse;
    i[a] = std::clamp(static_cast<int>(std::floor(g)), 0, r - 2);
    cell.u[a] = std::clamp(g - static_cast<float>(i[a]), 0.0f, 1.0f);
  }
  cell.base = (i[2] * r + i[1]) * r + i[0];
  cell.index = (i[2] * (r - 1) + i[1]) * (r - 1) + i[0];
  cell.z = i[2];
  return cell;
}

void blend(const Grid& grid, const Cell& cell, float out[kChannels]) {
  const std::size_t r = static_cast<std::size_t>(grid.resolution);
  const float* v = grid.values.data() + static_cast<std::size_t>(cell.base) * kChannels;
  const std::size_t dy = r * kChannels, dz = r * r * kChannels;
  const float ux = cell.u[0], uy = cell.u[1], uz = cell.u[2];
  for (int c = 0; c < kChannels; ++c) {
    const float c00 = v[c] + ux * (v[kChannels + c] - v[c]);
    const float c10 = v[dy + c] + ux * (v[dy + kChannels + c] - v[dy + c]);
    const float c01 = v[dz + c] + ux * (v[dz + kChannels + c] - v[dz + c]);
    const float c11 = v[dz + dy + c] + ux * (v[dz + dy + kChannels + c] - v[dz + dy + c]);
    const float c0 = c00 + uy * (c10 - c00), c1 = c01 + uy * (c11 - c01);
    out[c] = c0 + uz * (c1 - c0);
  }
}

// Single precision, as the grid values they take; the compositing sums below stay in double, and
// alpha = -expm1(-sigma step) keeps its relative precision for the tiny alphas of empty space.
float softplus(float x) {
  return x > 20 ? x : std::log1p(std::exp(x));
}
float sigmoid(float x) {
  return 1 / (1 + std::exp(-x));
}

// Visits the composited samples of the ray in order: visit(cell, raw values, t). Stops when
// visit returns false.
template <class Visit>
void march(const Grid& grid, const Occupancy& occupancy, const RaySettings& settings,
           const Ray& ray, Visit&& visit) {
  float t0 = 0, t1 = 0;
  if (!box_interval(ray, grid.bound, t0, t1)) return;
  const bool skipping = !occupancy.occupied.empty();
  const int cells = grid.resolution - 1, blocks = (cells + kBlock - 1) / kBlock;
  const float h = grid.spacing();
  for (int k = 0;; ++k) {
    const float t = t0 + (static_cast<float>(k) + ray.jitter) * settings.step;
    if (t >= t1) return;
    const Cell cell = locate(grid, ray.origin + t * ray.direction);
    if (!skipping) {
      // every cell occupied
    } else if (occupancy.occupied[static_cast<std::size_t>(cell.index)] == 0) {
      const int c[3] = {cell.base % grid.resolution,
                        (cell.base / grid.resolution) % grid.resolution, cell.z};
      const int b[3] = {c[0] / kBlock, c[1] / kBlock, c[2] / kBlock};
      if (occupancy.blocks[static_cast<std::size_t>((b[2] * blocks + b[1]) * blocks + b[0])] == 0) {
        float exit = t1;
        for (int a = 0; a < 3; ++a) {
          const float d = ray.direction[a];
          if (d == 0) continue;
          const int face = d > 0 ? std::min((b[a] + 1) * kBlock, cells) : b[a] * kBlock;
          exit = std::min(exit, (static_cast<float>(face) * h - grid.bound - ray.origin[a]) / d);
        }
        const float next = std::ceil((exit - t0) / settings.step - ray.jitter);
        if (next > static_cast<float>(k + 1)) k = static_cast<int>(next) - 1;
      }
      continue;
    }
    float raw[kChannels];
    blend(grid, cell, raw);
    if (!visit(cell, raw)) return;
  }
}

}  // namespace

void fill_blocks(Occupancy& occupancy, int resolution) {
  const int cells = resolution - 1, blocks = (cells + kBlock - 1) / kBlock;
  occupancy.blocks.assign(static_cast<std::size_t>(blocks) * static_cast<std::size_t>(blocks) *
                              static_cast<std::size_t>(blocks),
                          0);
  for (int z = 0; z < cells; ++z)
    for (int y = 0; y < cells; ++y)
      for (int x = 0; x < cells; ++x)
        if (occupancy.occupied[static_cast<std::size_t>((z * cells + y) * cells + x)] != 0)
          occupancy.blocks[static_cast<std::size_t>(((z / kBlock) * blocks + y / kBlock) * blocks +
                                                    x / kBlock)] = 1;
}

void sample_raw(const Grid& grid, const Eigen::Vector3f& p, float out[kChannels]) {
  blend(grid, locate(grid, p), out);
}

bool box_interval(const Ray& ray, float bound, float& t0, float& t1) {
  t0 = 0;
  t1 = std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a) {
    const float o = ray.origin[a], d = ray.direction[a];
    if (d == 0) {
      if (o < -bound || o > bound) return false;
      continue;
    }
    float near = (-bound - o) / d, far = (bound - o) / d;
    if (near > far) std::swap(near, far);
    t0 = std::max(t0, near);
    t1 = std::min(t1, far);
  }
  return t1 > t0;
}

Eigen::Vector3f render_ray(const Grid& grid, const Occupancy& occupancy,
                           const RaySettings& settings, const Ray& ray) {
  double transmittance = 1, colour[3] = {0, 0, 0};
  march(grid, occupancy, settings, ray, [&](const Cell&, const float* raw) {
    const double alpha = -std::expm1(-softplus(raw[0] + settings.shift) * settings.step);
    const double w = transmittance * alpha;
    for (int c = 0; c < 3; ++c) colour[c] += w * sigmoid(raw[c + 1]);
    transmittance *= 1 - alpha;
    return transmittance >= settings.termination;
  });
  Eigen::Vector3f out;
  for (int c = 0; c < 3; ++c)
    out[c] = static_cast<float>(colour[c] + transmittance * settings.background[c]);
  return out;
}

double ray_loss_and_gradient(const Grid& grid, const Occupancy& occupancy,
                             const RaySettings& settings, const Ray& ray,
                             const Eigen::Vector3f& target, double weight,
                             std::vector<SampleState>& scratch, std::vector<SampleGradient>& out) {
  scratch.clear();
  double transmittance = 1, colour[3] = {0, 0, 0};
  march(grid, occupancy, settings, ray, [&](const Cell& cell, const float* raw) {
    SampleState s;
    s.base = cell.base;
    s.z = cell.z;
    std::copy(cell.u, cell.u + 3, s.u);
    const float x = raw[0] + settings.shift;
    s.alpha = -std::expm1(-softplus(x) * settings.step);
    s.density_slope = sigmoid(x);
    s.transmittance = static_cast<float>(transmittance);
    for (int c = 0; c < 3; ++c) {
      s.colour[c] = sigmoid(raw[c + 1]);
      colour[c] += transmittance * s.alpha * s.colour[c];
    }
    scratch.push_back(s);
    transmittance *= 1 - s.alpha;
    return transmittance >= settings.termination;
  });
  double g[3], behind[3], loss = 0;
  for (int c = 0; c < 3; ++c) {
    const double residual = colour[c] + transmittance * settings.background[c] - target[c];
    loss += residual * residual;
    g[c] = 2 * residual * weight;
    behind[c] = settings.background[c];
  }
  for (auto s = scratch.rbegin(); s != scratch.rend(); ++s) {
    double dalpha = 0;
    for (int c = 0; c < 3; ++c) dalpha += g[c] * (s->colour[c] - behind[c]);
    dalpha *= s->transmittance;
    SampleGradient out_sample;
    out_sample.base = s->base;
    out_sample.z = s->z;
    std::copy(s->u, s->u + 3, out_sample.u);
    out_sample.gradient[0] =
        static_cast<float>(dalpha * settings.step * (1 - s->alpha) * s->density_slope);
    const double w = s->transmittance * s->alpha;
    for (int c = 0; c < 3; ++c) {
      out_sample.gradient[c + 1] = static_cast<float>(g[c] * w * s->colour[c] * (1 - s->colour[c]));
      behind[c] = s->alpha * s->colour[c] + (1 - s->alpha) * behind[c];
    }
    out.push_back(out_sample);
  }
  return loss;
}

void scatter_gradients(const std::vector<SampleGradient>& samples, int resolution, int z_begin,
                       int z_end, std::vector<float>& gradient,
                       std::vector<std::uint8_t>& touched) {
  const std::int32_t r = resolution;
  for (const auto& s : samples) {
    for (int dz = 0; dz < 2; ++dz) {
      const int z = s.z + dz;
      if (z < z_begin || z >= z_end) continue;
      const float wz = dz != 0 ? s.u[2] : 1 - s.u[2];
      for (int dy = 0; dy < 2; ++dy) {
        const float wy = dy != 0 ? s.u[1] : 1 - s.u[1];
        for (int dx = 0; dx < 2; ++dx) {
          const float w = wz * wy * (dx != 0 ? s.u[0] : 1 - s.u[0]);
          const std::int32_t v = s.base + (dz * r + dy) * r + dx;
          float* g = gradient.data() + static_cast<std::size_t>(v) * kChannels;
          for (int c = 0; c < kChannels; ++c) g[c] += w * s.gradient[c];
          touched[static_cast<std::size_t>(v)] = 1;
        }
      }
    }
  }
}

}  // namespace osvp::radiance_detail
