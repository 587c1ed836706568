// Training of the radiance field (model in radiance_field.hpp, per-ray kernels in
// radiance_field_kernels.hpp).
//
// One iteration: `rays_per_batch` pixels are drawn uniformly from all training pixels (with a
// random sample offset along each ray) by the seeded generator, serially. The batch is cut into
// kChunks fixed chunks that threads take in any order; each chunk renders its rays, computes the
// loss (1 / 3B) sum |C - target|^2 and the gradient of every composited sample, filed by the z slab
// of the sample's cell. The scatter then runs one task per slab of vertices (kSlabs, fixed): it
// walks the chunks in order and adds their samples' gradients to the vertices of its slab, so the
// sum at every vertex is taken in one fixed order whatever the number of threads: the bits do not
// depend on it.
//
// Regularizer and optimizer, only at the vertices the batch touched (sparse): every
// kTotalVariationInterval-th iteration, total variation kTotalVariationInterval * weight * sum
// over the 6 face neighbours n of (v - n) is added to each touched vertex's gradient (the
// gradient of weight / 2 * sum over grid edges of the squared difference, restricted to the
// touched vertices), per channel with density_tv or colour_tv; then Adam (beta 0.9, 0.99, eps 1e-8,
// step count per stage) updates those vertices only ("lazy" Adam: moments of untouched vertices
// do not decay). The learning rates decay exponentially to final_learning_rate_factor times
// themselves.
//
// Coarse to fine: at each stage the grid is resampled trilinearly at the finer vertices, the Adam
// moments restart, and the sample spacing shrinks with the grid spacing. The density offset
// `shift` is fixed from alpha_init at the coarsest step, so a raw value means the same density at
// every stage.
//
// Occupancy: after the warm-up and then every occupancy_interval iterations (and at each growth),
// a cell is marked empty when its largest step opacity (from the largest raw density of its 8
// vertices, an upper bound on every sample in it) is below occupancy_alpha. Empty cells are
// skipped by training and rendering alike; a pruned cell next to an occupied one shares vertices
// with it, so it can fill again.
//
// The defaults (RadianceFieldOptions) are measured in benchmarks/radiance_field_benchmark.cpp.
#include "analysis/evaluation/radiance_field.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

#include "analysis/evaluation/radiance_field_kernels.hpp"
#include "instances/base/error.hpp"
#include "instances/base/random.hpp"

namespace osvp {

using radiance_detail::Grid;
using radiance_detail::kChannels;
using radiance_detail::Occupancy;
using radiance_detail::Ray;
using radiance_detail::RaySettings;
using radiance_detail::SampleGradient;
using radiance_detail::SampleState;

namespace {

constexpr int kChunks = 32;
constexpr int kSlabs = 16;
constexpr int kTotalVariationInterval = 4;

// A fixed set of worker threads that run `tasks` indexed tasks; the caller works too.
class WorkerPool {
 public:
  explicit WorkerPool(int threads) {
    for (int t = 1; t < threads; ++t) workers_.emplace_back([this] { loop(); });
  }
  ~WorkerPool() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (auto& w : workers_) w.join();
  }
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  void run(int tasks, const std::function<void(int)>& task) {
    if (workers_.empty()) {
      for (int i = 0; i < tasks; ++i) task(i);
      return;
    }
    {
      const std::lock_guard lock(mutex_);
      task_ = &task;
      tasks_ = tasks;
      next_ = 0;
      pending_ = static_cast<int>(workers_.size());
      error_ = nullptr;
      ++generation_;
    }
    wake_.notify_all();
    work();
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
    task_ = nullptr;
    if (error_) std::rethrow_exception(error_);
  }

 private:
  void loop() {
    std::uint64_t seen = 0;
    for (;;) {
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
        if (stop_) return;
        seen = generation_;
      }
      work();
      const std::lock_guard lock(mutex_);
      if (--pending_ == 0) done_.notify_one();
    }
  }
  void work() {
    for (int i = next_.fetch_add(1); i < tasks_; i = next_.fetch_add(1)) {
      try {
        (*task_)(i);
      } catch (...) {
        const std::lock_guard lock(mutex_);
        if (!error_) error_ = std::current_exception();
      }
    }
  }

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* task_ = nullptr;
  int tasks_ = 0;
  std::atomic<int> next_{0};
  int pending_ = 0;
  std::uint64_t generation_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

int thread_count(int requested) {
  return requested > 0 ? requested
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

double softplus_inverse(double y) {
  return y + std::log(-std::expm1(-y));
}

// Raw density below which a cell's step opacity is below `alpha`.
float occupancy_threshold(double alpha, double step, double shift) {
  return static_cast<float>(softplus_inverse(-std::log1p(-alpha) / step) - shift);
}

Occupancy compute_occupancy(const Grid& grid, float threshold, WorkerPool& pool) {
  const int r = grid.resolution, cells = r - 1;
  Occupancy occupancy;
  occupancy.occupied.assign(static_cast<std::size_t>(cells) * static_cast<std::size_t>(cells) *
                                static_cast<std::size_t>(cells),
                            0);
  const auto at = [&](int x, int y, int z) {
    return grid.values[(static_cast<std::size_t>((z * r + y) * r + x)) * kChannels];
  };
  pool.run(cells, [&](int z) {
    for (int y = 0; y < cells; ++y) {
      for (int x = 0; x < cells; ++x) {
        float largest = at(x, y, z);
        for (int corner = 1; corner < 8; ++corner)
          largest =
              std::max(largest, at(x + (corner & 1), y + ((corner >> 1) & 1), z + (corner >> 2)));
        occupancy.occupied[static_cast<std::size_t>((z * cells + y) * cells + x)] =
            largest >= threshold ? 1 : 0;
      }
    }
  });
  radiance_detail::fill_blocks(occupancy, r);
  return occupancy;
}

double occupied_share(const Occupancy& occupancy) {
  if (occupancy.occupied.empty()) return 1;
  std::size_t n = 0;
  for (auto o : occupancy.occupied) n += o;
  return static_cast<double>(n) / static_cast<double>(occupancy.occupied.size());
}

// The grid resampled trilinearly at `resolution` vertices per side.
Grid upsample(const Grid& coarse, int resolution, WorkerPool& pool) {
  Grid fine;
  fine.resolution = resolution;
  fine.bound = coarse.bound;
  fine.values.assign(fine.vertices() * kChannels, 0);
  const float h = fine.spacing();
  pool.run(resolution, [&](int z) {
    for (int y = 0; y < resolution; ++y) {
      for (int x = 0; x < resolution; ++x) {
        const Eigen::Vector3f p(-fine.bound + h * static_cast<float>(x),
                                -fine.bound + h * static_cast<float>(y),
                                -fine.bound + h * static_cast<float>(z));
        radiance_detail::sample_raw(
            coarse, p,
            fine.values.data() +
                static_cast<std::size_t>((z * resolution + y) * resolution + x) * kChannels);
      }
    }
  });
  return fine;
}

struct TrainingView {
  Eigen::Matrix3f rotation;
  Eigen::Vector3f origin;
  CameraIntrinsics camera;
  const RgbImage* image = nullptr;
};

Ray pixel_ray(const TrainingView& view, int x, int y, float jitter) {
  const Eigen::Vector3f in_camera(static_cast<float>((x + 0.5 - view.camera.cx) / view.camera.fx),
                                  static_cast<float>((y + 0.5 - view.camera.cy) / view.camera.fy),
                                  1.0f);
  return Ray{view.origin, (view.rotation * in_camera).normalized(), jitter};
}

void validate(const std::vector<PosedImage>& views, const RadianceFieldOptions& o) {
  const auto fail = [](const std::string& problem) {
    throw InputError("radiance field: " + problem);
  };
  if (views.empty()) fail("no training view");
  for (std::size_t i = 0; i < views.size(); ++i) {
    const auto& v = views[i];
    if (v.image.width != v.camera.width || v.image.height != v.camera.height ||
        v.image.rgb.size() != 3 * static_cast<std::size_t>(v.image.width) *
                                  static_cast<std::size_t>(v.image.height) ||
        v.image.width <= 0 || v.image.height <= 0)
      fail("view " + std::to_string(i) + ": image size does not match its camera");
    if (!(v.camera.fx > 0) || !(v.camera.fy > 0))
      fail("view " + std::to_string(i) + ": focal length must be > 0");
  }
  if (!(o.bound > 0)) fail("bound must be > 0");
  if (o.iterations < 0) fail("iterations must be >= 0");
  if (o.threads < 0) fail("threads must be >= 0");
  if (o.grid_sizes.empty()) fail("no grid size");
  for (int r : o.grid_sizes)
    if (r < 2 || r > 512) fail("grid sizes must be in [2, 512]");
  if (o.grid_growth_at.size() + 1 != o.grid_sizes.size())
    fail("one growth point per later grid size");
  double previous = 0;
  for (double g : o.grid_growth_at) {
    if (!(g >= previous && g < 1)) fail("growth points must increase within [0, 1)");
    previous = g;
  }
  if (o.rays_per_batch < 1) fail("rays per batch must be >= 1");
  if (!(o.step_ratio > 0)) fail("step ratio must be > 0");
  if (!(o.density_learning_rate > 0) || !(o.colour_learning_rate > 0) ||
      !(o.final_learning_rate_factor > 0))
    fail("learning rates must be > 0");
  if (!(o.density_tv >= 0) || !(o.colour_tv >= 0)) fail("TV weights must be >= 0");
  if (!(o.alpha_init > 0 && o.alpha_init < 1)) fail("alpha_init must be in (0, 1)");
  if (!(o.occupancy_alpha >= 0 && o.occupancy_alpha < 1)) fail("occupancy alpha must be in [0, 1)");
  if (o.occupancy_interval < 1) fail("occupancy interval must be >= 1");
  if (!(o.occupancy_warmup >= 0 && o.occupancy_warmup <= 1))
    fail("occupancy warm-up must be in [0, 1]");
  if (!(o.termination >= 0 && o.termination < 1)) fail("termination must be in [0, 1)");
  for (int c = 0; c < 3; ++c)
    if (!(o.background[c] >= 0 && o.background[c] <= 1)) fail("background must be in [0, 1]");
}

// What a trained field keeps.
struct FieldData {
  RadianceFieldOptions options;
  Grid grid;
  Occupancy occupancy;
  RaySettings settings;
  RadianceFieldReport report;
};

// The optimizer and the per-iteration buffers of one stage.
class Trainer {
 public:
  Trainer(const std::vector<PosedImage>& views, const RadianceFieldOptions& options,
          FieldData& state, WorkerPool& pool)
      : options_(options), state_(state), pool_(pool), random_(options.seed) {
    for (const auto& v : views) {
      TrainingView t;
      t.rotation = v.pose.rotation().cast<float>();
      t.origin = v.pose.position().cast<float>();
      t.camera = v.camera;
      t.image = &v.image;
      views_.push_back(t);
      pixel_offsets_.push_back(total_pixels_);
      total_pixels_ +=
          static_cast<std::uint64_t>(v.image.width) * static_cast<std::uint64_t>(v.image.height);
    }
    chunks_.resize(kChunks);
  }

  void start_stage(int resolution) {
    Grid& grid = state_.grid;
    grid = grid.resolution == 0 ? initial_grid(resolution) : upsample(grid, resolution, pool_);
    state_.settings.step = static_cast<float>(options_.step_ratio) * grid.spacing();
    const std::size_t n = grid.values.size();
    first_moment_.assign(n, 0);
    second_moment_.assign(n, 0);
    gradient_.assign(n, 0);
    touched_.assign(grid.vertices(), 0);
    adam_step_ = 0;
    slab_of_z_.assign(static_cast<std::size_t>(resolution), 0);
    for (int slab = 0; slab < kSlabs; ++slab)
      for (int z = slab * resolution / kSlabs; z < (slab + 1) * resolution / kSlabs; ++z)
        slab_of_z_[static_cast<std::size_t>(z)] = slab;
    if (pruning_) update_occupancy();
  }

  void update_occupancy() {
    pruning_ = true;
    state_.occupancy = compute_occupancy(
        state_.grid,
        occupancy_threshold(options_.occupancy_alpha, state_.settings.step, state_.settings.shift),
        pool_);
  }

  // One Adam step on a batch (`iteration` counts over all stages and times the regularizer);
  // returns the batch MSE.
  double iterate(int iteration, double decay) {
    draw_batch();
    pool_.run(kChunks, [&](int c) { trace_chunk(c); });
    double loss = 0;
    std::int64_t samples = 0;
    for (const auto& chunk : chunks_) {
      loss += chunk.loss;
      samples += chunk.samples_traced;
    }
    samples_ = samples;
    const int r = state_.grid.resolution;
    pool_.run(kSlabs, [&](int s) {
      auto& list = touched_lists_[static_cast<std::size_t>(s)];
      list.clear();
      const int z_begin = s * r / kSlabs, z_end = (s + 1) * r / kSlabs;
      for (const auto& chunk : chunks_)
        radiance_detail::scatter_gradients(chunk.slabs[static_cast<std::size_t>(s)], r, z_begin,
                                           z_end, gradient_, touched_);
      collect_touched(static_cast<std::size_t>(z_begin) * static_cast<std::size_t>(r * r),
                      static_cast<std::size_t>(z_end) * static_cast<std::size_t>(r * r), list);
    });
    if (iteration % kTotalVariationInterval == 0)
      pool_.run(kSlabs,
                [&](int s) { add_total_variation(touched_lists_[static_cast<std::size_t>(s)]); });
    ++adam_step_;
    pool_.run(kSlabs, [&](int s) { adam(touched_lists_[static_cast<std::size_t>(s)], decay); });
    return loss / (3.0 * static_cast<double>(options_.rays_per_batch));
  }

  [[nodiscard]] double samples_per_ray() const {
    return static_cast<double>(samples_) / static_cast<double>(options_.rays_per_batch);
  }

 private:
  struct Chunk {
    std::vector<Ray> rays;
    std::vector<Eigen::Vector3f> targets;
    std::vector<std::vector<SampleGradient>> slabs =
        std::vector<std::vector<SampleGradient>>(kSlabs);
    std::vector<SampleGradient> samples;
    std::vector<SampleState> scratch;
    double loss = 0;
    std::int64_t samples_traced = 0;
  };

  Grid initial_grid(int resolution) const {
    Grid grid;
    grid.resolution = resolution;
    grid.bound = static_cast<float>(options_.bound);
    grid.values.assign(grid.vertices() * kChannels, 0);
    return grid;
  }

  void draw_batch() {
    const int b = options_.rays_per_batch;
    for (int c = 0; c < kChunks; ++c) {
      auto& chunk = chunks_[static_cast<std::size_t>(c)];
      chunk.rays.clear();
      chunk.targets.clear();
      const int begin = c * b / kChunks, end = (c + 1) * b / kChunks;
      for (int i = begin; i < end; ++i) {
        const std::uint64_t pixel = random_.below(total_pixels_);
        const auto v = static_cast<std::size_t>(
            std::upper_bound(pixel_offsets_.begin(), pixel_offsets_.end(), pixel) -
            pixel_offsets_.begin() - 1);
        const auto& view = views_[v];
        const auto local = pixel - pixel_offsets_[v];
        const int x = static_cast<int>(local % static_cast<std::uint64_t>(view.image->width));
        const int y = static_cast<int>(local / static_cast<std::uint64_t>(view.image->width));
        chunk.rays.push_back(pixel_ray(view, x, y, static_cast<float>(random_.uniform())));
        const float* t = view.image->at(x, y);
        chunk.targets.emplace_back(t[0], t[1], t[2]);
      }
    }
  }

  void trace_chunk(int c) {
    auto& chunk = chunks_[static_cast<std::size_t>(c)];
    for (auto& slab : chunk.slabs) slab.clear();
    chunk.loss = 0;
    chunk.samples_traced = 0;
    const double weight = 1.0 / (3.0 * static_cast<double>(options_.rays_per_batch));
    for (std::size_t i = 0; i < chunk.rays.size(); ++i) {
      chunk.samples.clear();
      chunk.loss += radiance_detail::ray_loss_and_gradient(
          state_.grid, state_.occupancy, state_.settings, chunk.rays[i], chunk.targets[i], weight,
          chunk.scratch, chunk.samples);
      chunk.samples_traced += static_cast<std::int64_t>(chunk.samples.size());
      for (const auto& s : chunk.samples) {
        // The cell's vertices lie in z and z + 1: file it with each slab that holds one.
        const int low = slab_of_z_[static_cast<std::size_t>(s.z)];
        const int high = slab_of_z_[static_cast<std::size_t>(s.z + 1)];
        chunk.slabs[static_cast<std::size_t>(low)].push_back(s);
        if (high != low) chunk.slabs[static_cast<std::size_t>(high)].push_back(s);
      }
    }
  }

  // The touched vertices in [begin, end), in memory order (the order of the scatter would send
  // the regularizer and Adam to random places in four grid-sized arrays).
  void collect_touched(std::size_t begin, std::size_t end, std::vector<std::int32_t>& list) const {
    list.clear();
    const std::uint8_t* flags = touched_.data();
    std::size_t i = begin;
    for (; i + 8 <= end; i += 8) {
      std::uint64_t word = 0;
      std::memcpy(&word, flags + i, 8);
      if (word == 0) continue;
      for (std::size_t k = i; k < i + 8; ++k)
        if (flags[k] != 0) list.push_back(static_cast<std::int32_t>(k));
    }
    for (; i < end; ++i)
      if (flags[i] != 0) list.push_back(static_cast<std::int32_t>(i));
  }

  // The regularizer runs every kTotalVariationInterval iterations with that many times its weight
  // (the same weight per iteration on average; Plenoxels likewise regularizes a subset of the
  // grid per step): it reads six neighbours per vertex, as much memory traffic as Adam itself.
  void add_total_variation(const std::vector<std::int32_t>& vertices) {
    const Grid& grid = state_.grid;
    const int r = grid.resolution;
    constexpr float kScale = kTotalVariationInterval;
    const float weights[kChannels] = {static_cast<float>(options_.density_tv) * kScale,
                                      static_cast<float>(options_.colour_tv) * kScale,
                                      static_cast<float>(options_.colour_tv) * kScale,
                                      static_cast<float>(options_.colour_tv) * kScale};
    if (weights[0] == 0 && weights[1] == 0) return;
    const std::int32_t strides[3] = {1, r, r * r};
    for (const std::int32_t v : vertices) {
      const int coordinate[3] = {v % r, (v / r) % r, v / (r * r)};
      const float* value = grid.values.data() + static_cast<std::size_t>(v) * kChannels;
      float* g = gradient_.data() + static_cast<std::size_t>(v) * kChannels;
      for (int a = 0; a < 3; ++a) {
        for (int side = -1; side <= 1; side += 2) {
          const int n = coordinate[a] + side;
          if (n < 0 || n >= r) continue;
          const float* other =
              grid.values.data() + static_cast<std::size_t>(v + side * strides[a]) * kChannels;
          for (int c = 0; c < kChannels; ++c) g[c] += weights[c] * (value[c] - other[c]);
        }
      }
    }
  }

  void adam(const std::vector<std::int32_t>& vertices, double decay) {
    constexpr double kBeta1 = 0.9, kBeta2 = 0.99, kEpsilon = 1e-8;
    const double correction1 = 1 - std::pow(kBeta1, adam_step_);
    const double correction2 = 1 - std::pow(kBeta2, adam_step_);
    const double scale = decay * std::sqrt(correction2) / correction1;
    const float rates[kChannels] = {static_cast<float>(options_.density_learning_rate * scale),
                                    static_cast<float>(options_.colour_learning_rate * scale),
                                    static_cast<float>(options_.colour_learning_rate * scale),
                                    static_cast<float>(options_.colour_learning_rate * scale)};
    for (const std::int32_t v : vertices) {
      for (int c = 0; c < kChannels; ++c) {
        const std::size_t i = static_cast<std::size_t>(v) * kChannels + static_cast<std::size_t>(c);
        const float g = gradient_[i];
        first_moment_[i] =
            static_cast<float>(kBeta1) * first_moment_[i] + static_cast<float>(1 - kBeta1) * g;
        second_moment_[i] =
            static_cast<float>(kBeta2) * second_moment_[i] + static_cast<float>(1 - kBeta2) * g * g;
        state_.grid.values[i] -= rates[c] * first_moment_[i] /
                                 (std::sqrt(second_moment_[i]) + static_cast<float>(kEpsilon));
        gradient_[i] = 0;
      }
      touched_[static_cast<std::size_t>(v)] = 0;
    }
  }

  const RadianceFieldOptions& options_;
  FieldData& state_;
  WorkerPool& pool_;
  Random random_;
  std::vector<TrainingView> views_;
  std::vector<std::uint64_t> pixel_offsets_;
  std::uint64_t total_pixels_ = 0;
  std::vector<Chunk> chunks_;
  std::vector<std::vector<std::int32_t>> touched_lists_ =
      std::vector<std::vector<std::int32_t>>(kSlabs);
  std::vector<float> first_moment_, second_moment_, gradient_;
  std::vector<std::uint8_t> touched_;
  std::vector<int> slab_of_z_;  // the scatter task of each vertex layer
  int adam_step_ = 0;
  bool pruning_ = false;
  std::int64_t samples_ = 0;
};

}  // namespace

struct RadianceField::State : FieldData {};

RadianceField RadianceField::train(const std::vector<PosedImage>& views,
                                   const RadianceFieldOptions& options,
                                   const std::function<void(int, double)>& progress) {
  validate(views, options);
  const auto start = std::chrono::steady_clock::now();
  auto state = std::make_unique<State>();
  state->options = options;
  state->options.iterations =
      options.iterations > 0 ? options.iterations : RadianceFieldOptions::kDefaultIterations;
  const RadianceFieldOptions& o = state->options;
  state->settings.background = o.background;
  state->settings.termination = static_cast<float>(o.termination);
  const double first_step = o.step_ratio * 2 * o.bound / (o.grid_sizes.front() - 1);
  state->settings.shift =
      static_cast<float>(softplus_inverse(-std::log1p(-o.alpha_init) / first_step));

  WorkerPool pool(thread_count(o.threads));
  Trainer trainer(views, o, *state, pool);
  const int n = o.iterations;
  std::size_t stage = 0;
  trainer.start_stage(o.grid_sizes.front());
  const int warmup = static_cast<int>(std::lround(o.occupancy_warmup * n));
  const int recent = std::max(1, std::min(100, n / 10));
  double recent_loss = 0;
  for (int it = 0; it < n; ++it) {
    while (stage + 1 < o.grid_sizes.size() &&
           it >= static_cast<int>(std::lround(o.grid_growth_at[stage] * n))) {
      ++stage;
      trainer.start_stage(o.grid_sizes[stage]);
    }
    if (o.occupancy_alpha > 0 && it >= warmup && (it - warmup) % o.occupancy_interval == 0)
      trainer.update_occupancy();
    const double decay =
        std::pow(o.final_learning_rate_factor, static_cast<double>(it) / std::max(1, n - 1));
    const double loss = trainer.iterate(it, decay);
    if (it >= n - recent) recent_loss += loss;
    if (progress && ((it + 1) % 50 == 0 || it + 1 == n)) progress(it + 1, loss);
  }
  state->report.iterations = n;
  state->report.final_grid = state->grid.resolution;
  state->report.final_loss = recent_loss / recent;
  state->report.occupied_share = occupied_share(state->occupancy);
  state->report.samples_per_ray = trainer.samples_per_ray();
  state->report.train_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return RadianceField(std::move(state));
}

RgbImage RadianceField::render(const CameraIntrinsics& camera, const CameraPose& pose) const {
  if (camera.width <= 0 || camera.height <= 0) throw InputError("radiance field: empty camera");
  RgbImage image{camera.width, camera.height,
                 std::vector<float>(3 * static_cast<std::size_t>(camera.width) *
                                    static_cast<std::size_t>(camera.height))};
  TrainingView view;
  view.rotation = pose.rotation().cast<float>();
  view.origin = pose.position().cast<float>();
  view.camera = camera;
  WorkerPool pool(std::min(thread_count(state_->options.threads), camera.height));
  pool.run(camera.height, [&](int y) {
    for (int x = 0; x < camera.width; ++x) {
      const Eigen::Vector3f c = radiance_detail::render_ray(
          state_->grid, state_->occupancy, state_->settings, pixel_ray(view, x, y, 0.5f));
      std::copy(c.data(), c.data() + 3, image.at(x, y));
    }
  });
  return image;
}

const RadianceFieldReport& RadianceField::report() const {
  return state_->report;
}

RadianceField::RadianceField(std::unique_ptr<State> state) : state_(std::move(state)) {}
RadianceField::RadianceField(RadianceField&&) noexcept = default;
RadianceField& RadianceField::operator=(RadianceField&&) noexcept = default;
RadianceField::~RadianceField() = default;

}  // namespace osvp
