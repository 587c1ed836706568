// Simulated capture: the ray caster against analytic geometry and brute force, vertex colours,
// the transforms.json schema, PNG files and `osvp capture` end to end.
#include <gtest/gtest.h>
#include <stb_image_write.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "analysis/capture/capture.hpp"
#include "analysis/capture/png_image.hpp"
#include "analysis/capture/ray_caster.hpp"
#include "analysis/capture/transforms_json.hpp"
#include "instances/base/error.hpp"
#include "instances/base/random.hpp"
#include "instances/mesh/builtin_shapes.hpp"
#include "instances/mesh/mesh_loader.hpp"
#include "instances/mesh/normalization.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

namespace fs = std::filesystem;
using testing::run_osvp;
using testing::TempDir;

int opaque_pixels(const RgbaImage& image) {
  int n = 0;
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) n += image.pixels[i] == 255 ? 1 : 0;
  return n;
}

bool pixel_is_clear(const RgbaImage& image, int x, int y) {
  const std::uint8_t* p = image.at(x, y);
  return p[0] == 0 && p[1] == 0 && p[2] == 0 && p[3] == 0;
}

// A ray origin 1.2 to 3.2 from the centre in a random direction and a random target in the
// centred unit cube, drawn in a fixed order (within one expression the order would be the
// compiler's choice).
std::pair<Eigen::Vector3d, Eigen::Vector3d> random_ray_towards_the_centre(Random& random) {
  const double distance = 1.2 + 2 * random.uniform();
  const double x = 2 * random.uniform() - 1, y = 2 * random.uniform() - 1;
  const Eigen::Vector3d origin =
      distance * Eigen::Vector3d(x, y, 2 * random.uniform() - 1).normalized();
  const double tx = random.uniform() - 0.5, ty = random.uniform() - 0.5;
  return {origin, Eigen::Vector3d(tx, ty, random.uniform() - 0.5)};
}

TEST(RayCaster, SilhouetteOfTheSphereIsTheProjectedDisc) {
  // A unit sphere on the optical axis at distance D is seen under the half-angle asin(1 / D); its
  // image is the ellipse of semi-axes fx tan, fy tan around the principal point, of area
  // pi fx fy / (D^2 - 1). The icosphere is inscribed in the sphere, so slightly smaller.
  const MeshRayCaster caster(normalize_mesh(builtin_shape("sphere")).mesh);
  const CameraIntrinsics camera;
  for (const double distance : {3.0, 3.5}) {  // the disc fits in the image
    const RgbaImage image = render_image(caster, camera, look_at({0, 0, distance}));
    const double disc = M_PI * camera.fx * camera.fy / (distance * distance - 1);
    EXPECT_NEAR(opaque_pixels(image) / disc, 1.0, 0.01) << distance;
    EXPECT_EQ(image.at(324, 248)[3], 255);
    for (const auto& [x, y] : {std::pair{0, 0}, {639, 0}, {0, 479}, {639, 479}})
      EXPECT_TRUE(pixel_is_clear(image, x, y));
  }
  // Off the axis too: a view from the side sees the same disc (the camera looks at the centre).
  const RgbaImage side = render_image(caster, camera, look_at({2, -1, 1.5}));
  const double d2 = 4 + 1 + 2.25;
  EXPECT_NEAR(opaque_pixels(side) / (M_PI * camera.fx * camera.fy / (d2 - 1)), 1.0, 0.01);
}

TEST(RayCaster, HitsTheSphereWhereTheAnalyticIntersectionIs) {
  // Rays from radius 3 towards points within 0.9 of the centre meet a sphere of radius r at
  // t(r) = -b - sqrt(b^2 - |o|^2 + r^2), b = o . d. The icosphere lies between its inscribed
  // sphere (radius r_in, the smallest distance of a face plane to the centre) and the unit
  // sphere through its vertices, so the hit lies in [t(1), t(r_in)].
  // Embree works in single precision: its hits are within 1e-6 instead of 1e-12.
  for (const auto& [engine, eps] :
       {std::pair{RayEngine::kOwnBvh, 1e-12}, {RayEngine::kEmbree, 1e-6}}) {
    const MeshRayCaster caster(normalize_mesh(builtin_shape("sphere")).mesh, engine);
    double inscribed = 1;
    for (const auto& t : caster.mesh().triangles) {
      const auto& a = caster.mesh().vertices[t[0]];
      const Eigen::Vector3d n =
          (caster.mesh().vertices[t[1]] - a).cross(caster.mesh().vertices[t[2]] - a).normalized();
      inscribed = std::min(inscribed, std::abs(n.dot(a)));
    }
    ASSERT_GT(inscribed, 0.99);
    Random random(3);
    for (int r = 0; r < 2000; ++r) {
      const Eigen::Vector3d o =
          3 * Eigen::Vector3d(2 * random.uniform() - 1, 2 * random.uniform() - 1,
                              2 * random.uniform() - 1)
                  .normalized();
      Eigen::Vector3d target;
      do {
        target = Eigen::Vector3d(2 * random.uniform() - 1, 2 * random.uniform() - 1,
                                 2 * random.uniform() - 1) *
                 0.9;
      } while (target.norm() > 0.9);
      const Eigen::Vector3d d = (target - o).normalized();
      const auto hit = caster.intersect(o, d);
      ASSERT_TRUE(hit) << r;
      const double b = o.dot(d);
      const auto t_at = [&](double radius) {
        return -b - std::sqrt(b * b - o.squaredNorm() + radius * radius);
      };
      EXPECT_GE(hit->t, t_at(1) - eps) << r;
      EXPECT_LE(hit->t, t_at(inscribed) + eps) << r;
      // The reported triangle and barycentrics give the hit point.
      const auto& tri = caster.mesh().triangles[static_cast<std::size_t>(hit->triangle)];
      const auto& vs = caster.mesh().vertices;
      const Eigen::Vector3d point =
          (1 - hit->u - hit->v) * vs[tri[0]] + hit->u * vs[tri[1]] + hit->v * vs[tri[2]];
      EXPECT_LT((point - (o + hit->t * d)).norm(), eps);
    }
    // A ray that misses, and one stopped by t_max.
    EXPECT_FALSE(caster.intersect({0, 0, 3}, {0, 1, 0}));
    EXPECT_FALSE(caster.intersect({0, 0, 3}, {0, 0, -1}, 1.5));
    EXPECT_TRUE(caster.intersect({0, 0, 3}, {0, 0, -1}, 2.5));
  }
}

TEST(RayCaster, HierarchyFindsWhatBruteForceFinds) {
  // The mug has concave parts and thin walls: near and far hits, many overlapping boxes.
  const MeshRayCaster caster(normalize_mesh(builtin_shape("default")).mesh, RayEngine::kOwnBvh);
  EXPECT_GT(caster.num_nodes(), 100);
  Random random(9);
  int hits = 0;
  for (int r = 0; r < 3000; ++r) {
    const auto [o, target] = random_ray_towards_the_centre(random);
    Eigen::Vector3d d = (target - o).normalized();
    if (r % 100 == 0) d = Eigen::Vector3d(0, 0, o.z() > 0 ? -1 : 1);  // zero components
    const auto fast = caster.intersect(o, d);
    const auto slow = caster.intersect_brute_force(o, d);
    ASSERT_EQ(fast.has_value(), slow.has_value()) << r;
    if (!fast) continue;
    ++hits;
    ASSERT_EQ(fast->triangle, slow->triangle) << r;
    ASSERT_EQ(fast->t, slow->t) << r;
  }
  EXPECT_GT(hits, 1500);
}

TEST(RayCaster, VertexColoursComeThroughWithTheShading) {
  // Two separate squares in the plane z = 0: red at x < 0, green at x > 0, seen from (0, 0, 3).
  // The fixed light l = (0.3, 0.2, 1) / |.| meets the normal (0, 0, 1) at cos = 1 / sqrt(1.13):
  // intensity 0.3 + 0.7 cos. With the headlight the centre ray has cos = 1 (full intensity).
  TriangleMesh mesh;
  const auto add_square = [&](double x0, const Eigen::Vector3f& colour) {
    const auto base = static_cast<std::int32_t>(mesh.vertices.size());
    for (const auto& [x, y] : {std::pair{x0, -0.5}, {x0 + 1, -0.5}, {x0 + 1, 0.5}, {x0, 0.5}}) {
      mesh.vertices.emplace_back(x, y, 0);
      mesh.vertex_colors.push_back(colour);
    }
    mesh.triangles.push_back({base, base + 1, base + 2});
    mesh.triangles.push_back({base, base + 2, base + 3});
  };
  add_square(-1, {1, 0, 0});
  add_square(0, {0, 1, 0});
  const MeshRayCaster caster(mesh);
  const CameraIntrinsics camera;
  const CameraPose pose = look_at({0, 0, 3});
  const RgbaImage image = render_image(caster, camera, pose);
  const auto pixel_of = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d uv = *project(camera, pose, p);
    return std::pair{static_cast<int>(uv.x()), static_cast<int>(uv.y())};
  };
  const auto expected = static_cast<std::uint8_t>(std::lround(255 * (0.3 + 0.7 / std::sqrt(1.13))));
  const auto [rx, ry] = pixel_of({-0.5, 0, 0});
  const auto [gx, gy] = pixel_of({0.5, 0, 0});
  EXPECT_EQ(std::vector<int>(image.at(rx, ry), image.at(rx, ry) + 4),
            (std::vector<int>{expected, 0, 0, 255}));
  EXPECT_EQ(std::vector<int>(image.at(gx, gy), image.at(gx, gy) + 4),
            (std::vector<int>{0, expected, 0, 255}));
  // The uniform appearance: the neutral grey. With the headlight: brighter where the surface
  // faces the camera.
  RenderOptions uniform;
  uniform.appearance = AppearanceChoice::kUniform;
  const RgbaImage grey_image = render_image(caster, camera, pose, uniform);
  EXPECT_EQ(grey_image.at(rx, ry)[0],
            static_cast<std::uint8_t>(std::lround(255 * 0.7 * (0.3 + 0.7 / std::sqrt(1.13)))));
  RenderOptions headlight;
  headlight.lighting = Lighting::kHeadlight;
  const RgbaImage lit = render_image(caster, camera, pose, headlight);
  EXPECT_GE(lit.at(rx, ry)[0], 250);
  EXPECT_EQ(lit.at(rx, ry)[1], 0);
}

TEST(RayCaster, ImagesDoNotDependOnTheThreadCount) {
  // The procedural appearance (the mug has no colours), both engines, an image size that is not a
  // multiple of the tiles or packets.
  const TriangleMesh mesh = normalize_mesh(builtin_shape("default")).mesh;
  const CameraIntrinsics small = rescale_intrinsics(CameraIntrinsics{}, 203, 141);
  const CameraPose pose = look_at({1.5, -2, 1.8});
  for (const RayEngine engine : {RayEngine::kEmbree, RayEngine::kOwnBvh}) {
    const MeshRayCaster caster(mesh, engine);
    RenderOptions options;
    options.threads = 1;
    const RgbaImage one = render_image(caster, small, pose, options);
    EXPECT_GT(opaque_pixels(one), 2000);
    for (const int threads : {2, 3, 7}) {
      options.threads = threads;
      EXPECT_TRUE(render_image(caster, small, pose, options) == one) << threads;
    }
  }
}

TEST(PngImage, WritesAndReadsBackTheSamePixels) {
  TempDir dir;
  RgbaImage image;
  image.width = 7;
  image.height = 5;
  Random random(2);
  for (int i = 0; i < 7 * 5 * 4; ++i)
    image.pixels.push_back(static_cast<std::uint8_t>(random.below(256)));
  write_png(dir.file("a.png"), image);
  EXPECT_TRUE(read_png(dir.file("a.png")) == image);
  // Every zlib level is lossless; higher levels are not larger on compressible pixels.
  RgbaImage smooth;
  smooth.width = 64;
  smooth.height = 64;
  for (int i = 0; i < 64 * 64; ++i)
    for (int c = 0; c < 4; ++c)
      smooth.pixels.push_back(static_cast<std::uint8_t>((i / 64 + c) % 7));
  std::size_t previous = SIZE_MAX;
  for (const int level : {0, 1, 6, 9}) {
    const std::string file = dir.file("level" + std::to_string(level) + ".png");
    write_png(file, smooth, level);
    EXPECT_TRUE(read_png(file) == smooth) << level;
    const std::size_t size = encode_png(smooth, level).size();
    EXPECT_LE(size, previous) << level;
    previous = size;
    fs::remove(file);
  }
  EXPECT_THROW(encode_png(smooth, 10), std::invalid_argument);
  testing::write_text(dir.file("bad.png"), "not a png");
  EXPECT_THROW(read_png(dir.file("bad.png")), InputError);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator{}), 2);
}

TEST(TransformsJson, OpenGlPoseIsTheOpenCvPoseWithYAndZFlipped) {
  const CameraPose pose = look_at({1, 2, 2.5});
  const Eigen::Matrix4d gl = opengl_camera_to_world(pose);
  // The OpenGL camera looks along its -Z: towards the centre.
  EXPECT_LT((-gl.block<3, 1>(0, 2) - (-pose.position()).normalized()).norm(), 1e-15);
  const Eigen::Vector3d x = gl.block<3, 1>(0, 0), y = gl.block<3, 1>(0, 1);
  const Eigen::Vector3d t = gl.block<3, 1>(0, 3);
  EXPECT_EQ(x, pose.rotation().col(0));
  EXPECT_EQ(y, Eigen::Vector3d(-pose.rotation().col(1)));
  EXPECT_EQ(t, pose.position());
  EXPECT_EQ(pose_from_opengl(gl).matrix(), pose.matrix());
}

TEST(TransformsJson, RoundTripsThroughTheFile) {
  TransformsJson t;
  t.camera.fx = 600.125;
  t.aabb_scale = 4;
  TransformsOsvp o;
  o.mesh = "prior.glb";
  o.centre = {0.1, -0.2, 1.0 / 3};
  o.scale = 0.0734;
  o.metres_per_unit = 0.12;
  o.mesh_rotation =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  t.osvp = o;
  for (int k = 0; k < 3; ++k)
    t.frames.push_back(make_frame(look_at(Eigen::Vector3d(1 + k, 0.3, 2.0 / 3)), 10 + k, k));
  TempDir dir;
  write_transforms_json(dir.file("transforms.json"), t);
  const TransformsJson back = read_transforms_json(dir.path());  // a directory holding one
  EXPECT_EQ(back.camera.width, 640);
  EXPECT_EQ(back.camera.fx, 600.125);
  EXPECT_EQ(back.camera.cy, t.camera.cy);
  EXPECT_EQ(back.aabb_scale, 4);
  ASSERT_TRUE(back.osvp);
  EXPECT_EQ(back.osvp->mesh, "prior.glb");
  EXPECT_EQ(back.osvp->centre, o.centre);
  EXPECT_EQ(back.osvp->scale, o.scale);
  EXPECT_EQ(back.osvp->metres_per_unit, 0.12);
  EXPECT_EQ(back.osvp->mesh_rotation, o.mesh_rotation);
  ASSERT_EQ(back.frames.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(back.frames[k].file_path, "images/view_00" + std::to_string(k) + ".png");
    EXPECT_EQ(back.frames[k].transform_matrix, t.frames[k].transform_matrix);
    EXPECT_EQ(back.frames[k].view, 10 + k);
    EXPECT_EQ(back.frames[k].order, k);
  }
  const auto j = nlohmann::json::parse(testing::read_text(dir.file("transforms.json")));
  EXPECT_EQ(j["camera_model"], "OPENCV");
  EXPECT_NEAR(j["camera_angle_x"].get<double>(), 2 * std::atan(320 / 600.125), 1e-15);
  EXPECT_EQ(j["k1"], 0);
}

// A plan written by hand in the schema osvp plan writes: views at (0, 0, 3), (3, 0, 0), (-3, 0, 0)
// looking at the centre; OpenGL camera-to-world matrices worked out on paper from the look-at
// rule (x = (-z) x +Y, y = x x (-z); OpenGL columns x, -y, -z).
const char* kHandWrittenPlan = R"({
  "camera_model": "OPENCV", "w": 640, "h": 480,
  "fl_x": 610.4045, "fl_y": 608.8845, "cx": 324.7635, "cy": 248.3435,
  "k1": 0, "k2": 0, "p1": 0, "p2": 0,
  "camera_angle_x": 0.9656, "camera_angle_y": 0.7505, "aabb_scale": 2,
  "osvp": { "units": "object", "metres_per_unit": 0.1, "mesh": "builtin:sphere",
            "normalization": {"centre": [0, 0, 0], "scale": 1},
            "mesh_rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]] },
  "frames": [
    { "file_path": "images/view_000.png", "osvp_view": 0, "osvp_order": 0,
      "transform_matrix": [[-1, 0, 0, 0], [0, -1, 0, 0], [0, 0, 1, 3], [0, 0, 0, 1]] },
    { "file_path": "images/view_001.png", "osvp_view": 5, "osvp_order": 1,
      "transform_matrix": [[0, 0, 1, 3], [0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 0, 1]] },
    { "file_path": "images/view_002.png", "osvp_view": 9, "osvp_order": 2,
      "transform_matrix": [[0, 0, -1, -3], [0, -1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]] }
  ]
})";

TEST(TransformsJson, HandWrittenMatricesAreTheLookAtPoses) {
  TempDir dir;
  testing::write_text(dir.file("transforms.json"), kHandWrittenPlan);
  const TransformsJson t = read_transforms_json(dir.file("transforms.json"));
  const Eigen::Vector3d positions[] = {{0, 0, 3}, {3, 0, 0}, {-3, 0, 0}};
  ASSERT_EQ(t.frames.size(), 3u);
  for (int k = 0; k < 3; ++k)
    EXPECT_LT((t.frames[k].transform_matrix - opengl_camera_to_world(look_at(positions[k])))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-15)
        << k;
}

std::string read_error(const std::string& text) {
  TempDir dir;
  const std::string file = dir.file("transforms.json");
  testing::write_text(file, text);
  try {
    read_transforms_json(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string with(const std::string& from, const std::string& to) {
  std::string text = kHandWrittenPlan;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(TransformsJson, BadFilesGiveOneLineErrorsNamingTheProblem) {
  const struct {
    std::string text, expected;
  } cases[] = {
      {"", "file is empty"},
      {"{ \"w\": 640,", "invalid JSON"},
      {"[1, 2]", "must be a JSON object"},
      {with("\"fl_x\": 610.4045,", ""), "missing \"fl_x\""},
      {with("\"k1\": 0", "\"k1\": 0.1"), "\"k1\" must be 0"},
      {with("\"w\": 640", "\"w\": 0"), "\"w\" must be in"},
      {with("\"camera_model\": \"OPENCV\"", "\"camera_model\": \"OPENCV_FISHEYE\""),
       "camera_model"},
      {with("[[-1, 0, 0, 0], [0, -1, 0, 0]", "[[-2, 0, 0, 0], [0, -1, 0, 0]"),
       "frame 0: \"transform_matrix\" is not rigid"},
      {with("[0, 0, 1, 3], [0, 0, 0, 1]]", "[0, 0, 1, 3]]"),
       "frame 0: \"transform_matrix\" must be"},
      {with("images/view_001.png", "../view_001.png"), "frame 1: \"file_path\" must not contain"},
      {with("images/view_001.png", "/tmp/view_001.png"), "relative path"},
      {with("images/view_002.png", "images/view_002.jpg"), "must end in .png"},
      {with("images/view_002.png", "images/view_000.png"), "frame 2: \"file_path\""},
      {with("\"frames\": [", "\"frames\": 3, \"x\": ["), "\"frames\" must be an array"},
      {with("[[1, 0, 0], [0, 1, 0], [0, 0, 1]]", "[[1, 0, 0], [0, 1, 0], [0, 0, -1]]"),
       "\"mesh_rotation\" is not a rotation"},
      {with("\"osvp_view\": 5", "\"osvp_view\": -5"), "\"osvp_view\" must be in"},
  };
  for (const auto& c : cases) {
    const std::string message = read_error(c.text);
    EXPECT_NE(message.find(c.expected), std::string::npos) << message << " | " << c.expected;
    EXPECT_NE(message.find("transforms.json"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

std::set<std::string> files_under(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    out.insert(fs::relative(e.path(), dir).string() + (e.is_directory() ? "/" : ""));
  return out;
}

TEST(CaptureCommand, RendersEveryFrameIntoACompleteDataset) {
  TempDir dir;
  fs::create_directory(dir.file("plan"));
  const std::string plan = dir.file("plan/transforms.json");
  testing::write_text(plan, kHandWrittenPlan);
  const auto r = run_osvp("capture builtin:sphere '" + plan + "' -o '" + dir.file("data") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("3 x 640x480"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("appearance procedural (seed 1, frequency 4)"), std::string::npos) << r.out;
  EXPECT_EQ(
      files_under(dir.file("data")),
      (std::set<std::string>{".osvp-output", "images/", "images/view_000.png",
                             "images/view_001.png", "images/view_002.png", "transforms.json"}));
  EXPECT_EQ(testing::read_text(dir.file("data/transforms.json")), kHandWrittenPlan);
  // plan/, plan/transforms.json, data/, its marker, data/images/, 3 images, data/transforms.json:
  // no leftovers.
  EXPECT_EQ(files_under(dir.path()).size(), 9u);
  for (int k = 0; k < 3; ++k) {
    const RgbaImage image = read_png(dir.file("data/images/view_00" + std::to_string(k) + ".png"));
    EXPECT_EQ(image.width, 640);
    EXPECT_EQ(image.height, 480);
    EXPECT_EQ(image.at(324, 248)[3], 255);
    EXPECT_TRUE(pixel_is_clear(image, 0, 0));
    // The sphere's disc from distance 3, as in the ray caster's own test.
    EXPECT_NEAR(opaque_pixels(image) / (M_PI * 610.4045 * 608.8845 / 8), 1.0, 0.01);
  }

  // Default output: the plan's directory, which keeps its transforms.json untouched. It must be
  // an osvp output (as `osvp plan` leaves it): a hand-made folder is not osvp's to write into.
  const auto refused = run_osvp("capture builtin:sphere '" + dir.file("plan") + "'");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("not an osvp output"), std::string::npos) << refused.err;
  testing::write_text(dir.file("plan/.osvp-output"), "osvp-output 1\ntransforms.json\n");
  const auto d = run_osvp("capture builtin:sphere '" + dir.file("plan") + "'");
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_EQ(
      files_under(dir.file("plan")),
      (std::set<std::string>{".osvp-output", "images/", "images/view_000.png",
                             "images/view_001.png", "images/view_002.png", "transforms.json"}));
  EXPECT_EQ(testing::read_text(plan), kHandWrittenPlan);
  EXPECT_TRUE(read_png(dir.file("plan/images/view_001.png")) ==
              read_png(dir.file("data/images/view_001.png")));
}

TEST(CaptureCommand, ResizedImagesGetRescaledIntrinsics) {
  TempDir dir;
  testing::write_text(dir.file("transforms.json"), kHandWrittenPlan);
  const auto r = run_osvp("capture builtin:default '" + dir.file("transforms.json") + "' -o '" +
                          dir.file("small") + "' --width 320 --height 240");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const TransformsJson t = read_transforms_json(dir.file("small"));
  EXPECT_EQ(t.camera.width, 320);
  EXPECT_DOUBLE_EQ(t.camera.fx, 610.4045 / 2);
  EXPECT_DOUBLE_EQ(t.camera.cy, 248.3435 / 2);
  ASSERT_TRUE(t.osvp);
  EXPECT_EQ(t.osvp->mesh, "builtin:sphere");  // other keys are kept
  EXPECT_EQ(read_png(dir.file("small/images/view_002.png")).width, 320);
  // The size of the plan's own directory cannot change under its transforms.json.
  const auto same =
      run_osvp("capture builtin:default '" + dir.path() + "' --width 320 --height 240");
  EXPECT_NE(same.exit_code, 0);
  EXPECT_NE(same.err.find("other than the plan's directory"), std::string::npos) << same.err;
  EXPECT_FALSE(fs::exists(dir.file("images")));
}

TEST(CaptureCommand, BadInputsGiveOneLineErrorsAndWriteNothing) {
  TempDir dir;
  testing::write_text(dir.file("bad.json"), with("\"k2\": 0", "\"k2\": 1"));
  testing::write_text(dir.file("good.json"), kHandWrittenPlan);
  const struct {
    std::string args, expected;
  } cases[] = {
      {"builtin:sphere '" + dir.file("bad.json") + "' -o '" + dir.file("out") + "'",
       "bad.json: \"k2\" must be 0"},
      {"builtin:sphere '" + dir.file("missing.json") + "' -o '" + dir.file("out") + "'",
       "missing.json"},
      {"builtin:nothing '" + dir.file("good.json") + "' -o '" + dir.file("out") + "'", "nothing"},
      {"builtin:sphere '" + dir.file("good.json") + "' -o '" + dir.file("out") + "' --width 10",
       "--width and --height"},
      {"builtin:sphere '" + dir.file("good.json") + "' -o '" + dir.file("out") + "' --light sun",
       "--light"},
      {"builtin:sphere '" + dir.file("good.json") + "' -o '" + dir.file("good.json") + "'",
       "must be a directory"},
      {"builtin:sphere '" + dir.file("good.json") + "' -o '" + dir.file("out") +
           "' --appearance wood",
       "--appearance 'wood'"},
      {"builtin:sphere '" + dir.file("good.json") + "' -o '" + dir.file("out") +
           "' --appearance vertex-colors",
       "no vertex colours"},
  };
  for (const auto& c : cases) {
    const auto r = run_osvp("capture " + c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir.file("out")));
  }
  EXPECT_EQ(files_under(dir.path()), (std::set<std::string>{"bad.json", "good.json"}));
}

TEST(CaptureDataset, MeshIsRotatedThenNormalizedLikeThePrior) {
  // The box is longest along x; rotated by 90 degrees about z it is longest along y. The rotated
  // box seen from +x shows its long side, the unrotated one its short side.
  const TriangleMesh box = builtin_shape("box");
  const Eigen::Matrix3d quarter =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const TriangleMesh placed = mesh_in_plan_frame(box, quarter);
  double max_y = 0, max_norm = 0;
  for (const auto& v : placed.vertices) {
    max_y = std::max(max_y, v.y());
    max_norm = std::max(max_norm, v.norm());
  }
  const double radius = std::sqrt(0.8 * 0.8 + 0.6 * 0.6 + 0.4 * 0.4);
  EXPECT_NEAR(max_norm, 1.0, 1e-12);
  EXPECT_NEAR(max_y, 0.8 / radius, 1e-12);
}

// Embree against the own BVH (double precision, independently tested against brute force
// above): the same hits up to single-precision rounding. Where a ray passes within rounding of
// an edge, the two may pick either triangle of the edge, or one may miss a grazing hit; both are
// allowed only that close to an edge.
double edge_margin(const RayHit& hit) {
  return std::min({hit.u, hit.v, 1 - hit.u - hit.v});
}

TEST(RayCaster, EmbreeFindsWhatTheOwnBvhFinds) {
  for (const std::string name : {"default", "sphere", "torus", "cup"}) {
    const TriangleMesh mesh = normalize_mesh(builtin_shape(name)).mesh;
    const MeshRayCaster own(mesh, RayEngine::kOwnBvh), embree(mesh, RayEngine::kEmbree);
    EXPECT_EQ(embree.num_nodes(), 0);
    Random random(11);
    int hits = 0, same_triangle = 0;
    constexpr int kRays = 4000;
    for (int r = 0; r < kRays; ++r) {
      const auto [o, target] = random_ray_towards_the_centre(random);
      const Eigen::Vector3d d = (target - o).normalized();
      const auto a = own.intersect(o, d);
      const auto b = embree.intersect(o, d);
      if (a.has_value() != b.has_value()) {
        EXPECT_LT(edge_margin(a ? *a : *b), 1e-4) << name << " ray " << r;
        continue;
      }
      if (!a) continue;
      ++hits;
      EXPECT_NEAR(b->t, a->t, 1e-5) << name << " ray " << r;
      if (a->triangle == b->triangle) {
        ++same_triangle;
        // The points the barycentrics give: single precision is ill-conditioned for grazing
        // rays (one torus ray is 1.2e-4 off), so 5e-4 object units, a tenth of a pixel at the
        // view radius, and not 1e-6.
        const auto& tri = mesh.triangles[static_cast<std::size_t>(a->triangle)];
        const auto point = [&](const RayHit& h) {
          return Eigen::Vector3d((1 - h.u - h.v) * mesh.vertices[tri[0]] +
                                 h.u * mesh.vertices[tri[1]] + h.v * mesh.vertices[tri[2]]);
        };
        EXPECT_LT((point(*a) - point(*b)).norm(), 5e-4) << name << " ray " << r;
      } else {
        EXPECT_LT(edge_margin(*a), 1e-4) << name << " ray " << r;
      }
    }
    EXPECT_GT(hits, kRays / 4) << name;
    EXPECT_GE(same_triangle, hits - hits / 200) << name;  // at most 0.5 % near edges
  }
  // t_max and packets: a packet gives the single-ray hits.
  const MeshRayCaster embree(normalize_mesh(builtin_shape("sphere")).mesh);
  EXPECT_FALSE(embree.intersect({0, 0, 3}, {0, 0, -1}, 1.5));
  EXPECT_TRUE(embree.intersect({0, 0, 3}, {0, 0, -1}, 2.5));
  std::vector<Eigen::Vector3d> directions;
  for (int k = 0; k < 13; ++k)
    directions.push_back(Eigen::Vector3d(0.03 * k - 0.2, 0.4 - 0.05 * k, -1).normalized());
  std::vector<std::optional<RayHit>> packet(13);
  embree.intersect_packet({0, 0, 3}, directions.data(), 13, packet.data());
  int packet_hits = 0;
  for (int k = 0; k < 13; ++k) {
    const auto single = embree.intersect({0, 0, 3}, directions[static_cast<std::size_t>(k)]);
    ASSERT_EQ(packet[static_cast<std::size_t>(k)].has_value(), single.has_value()) << k;
    if (!single) continue;
    ++packet_hits;
    EXPECT_EQ(packet[static_cast<std::size_t>(k)]->triangle, single->triangle) << k;
    EXPECT_NEAR(packet[static_cast<std::size_t>(k)]->t, single->t, 1e-6) << k;
  }
  EXPECT_GT(packet_hits, 5);
}

TEST(RayCaster, EnginesRenderTheSameImage) {
  // Pixels differ only where a ray passes within rounding of an edge or the silhouette.
  const TriangleMesh mesh = normalize_mesh(builtin_shape("default")).mesh;
  const CameraIntrinsics camera = rescale_intrinsics(CameraIntrinsics{}, 320, 240);
  const CameraPose pose = look_at({2, 1.2, 1.5});
  const RgbaImage a = render_image(MeshRayCaster(mesh, RayEngine::kOwnBvh), camera, pose);
  const RgbaImage b = render_image(MeshRayCaster(mesh, RayEngine::kEmbree), camera, pose);
  int differ = 0;
  for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
    int most = 0;
    for (std::size_t c = 0; c < 4; ++c)
      most = std::max(most, std::abs(a.pixels[i + c] - b.pixels[i + c]));
    differ += most > 1 ? 1 : 0;
  }
  EXPECT_GT(opaque_pixels(a), 10000);
  EXPECT_LT(differ, opaque_pixels(a) / 500);
}

// A square [-1, 1]^2 in the plane z = 0 textured with a 16 x 16 image of four uniform 8 x 8
// blocks: rows 0-7 (the top, v > 1/2, y > 0) red | green, rows 8-15 blue | (200, 100, 50).
TriangleMesh textured_square() {
  TriangleMesh mesh;
  mesh.vertices = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  const Eigen::Vector2f uv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.corner_uvs = {{uv[0], uv[1], uv[2]}, {uv[0], uv[2], uv[3]}};
  mesh.triangle_textures = {0, 0};
  TextureImage texture;
  texture.width = texture.height = 16;
  texture.source = "blocks";
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const std::array<std::uint8_t, 3> block[2][2] = {{{255, 0, 0}, {0, 255, 0}},
                                                       {{0, 0, 255}, {200, 100, 50}}};
      for (const std::uint8_t c : block[y / 8][x / 8]) texture.rgb.push_back(c);
    }
  mesh.textures = {texture};
  return mesh;
}

TEST(Texture, RendersTheTexelColoursExpectedByHand) {
  const TriangleMesh mesh = textured_square();
  ASSERT_TRUE(mesh.has_texture());
  EXPECT_EQ(resolve_appearance(mesh, AppearanceChoice::kAuto), Appearance::kTexture);
  const CameraIntrinsics camera;
  const CameraPose pose = look_at({0, 0, 3});
  for (const RayEngine engine : {RayEngine::kEmbree, RayEngine::kOwnBvh}) {
    const RgbaImage image = render_image(MeshRayCaster(mesh, engine), camera, pose);
    // Fixed light: intensity 0.3 + 0.7 / sqrt(1.13) on the normal (0, 0, +-1) facing the camera.
    const double intensity = 0.3 + 0.7 / std::sqrt(1.13);
    const auto expect = [&](const Eigen::Vector3d& point, std::array<int, 3> texel) {
      const Eigen::Vector2d p = *project(camera, pose, point);
      const std::uint8_t* rgba = image.at(static_cast<int>(p.x()), static_cast<int>(p.y()));
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(rgba[c], std::lround(intensity * texel[static_cast<std::size_t>(c)]))
            << point.transpose() << " channel " << c;
      EXPECT_EQ(rgba[3], 255);
    };
    expect({-0.5, 0.5, 0}, {255, 0, 0});
    expect({0.5, 0.5, 0}, {0, 255, 0});
    expect({-0.5, -0.5, 0}, {0, 0, 255});
    expect({0.5, -0.5, 0}, {200, 100, 50});
    expect({0.9, -0.1, 0}, {200, 100, 50});  // in the second triangle
    EXPECT_TRUE(pixel_is_clear(image, 0, 0));
  }
  // Bilinear between texel centres, repeating outside [0, 1].
  const TextureImage& t = mesh.textures[0];
  EXPECT_FLOAT_EQ(sample_texture(t, {0.5f, 0.75f}).x(), 0.5f);  // halfway red | green
  EXPECT_FLOAT_EQ(sample_texture(t, {0.5f, 0.75f}).y(), 0.5f);
  EXPECT_EQ(sample_texture(t, {1.25f, -0.25f}), sample_texture(t, {0.25f, 0.75f}));
  EXPECT_FLOAT_EQ(sample_texture(t, {1.25f, -0.25f}).x(), 1.0f);
}

TEST(Texture, InconsistentTextureDataAreRejected) {
  TriangleMesh mesh = textured_square();
  mesh.triangle_textures[1] = 1;
  EXPECT_THROW(MeshRayCaster{mesh}, InputError);
  mesh = textured_square();
  mesh.corner_uvs.pop_back();
  EXPECT_THROW(MeshRayCaster{mesh}, InputError);
  mesh = textured_square();
  mesh.textures[0].rgb.pop_back();
  EXPECT_THROW(MeshRayCaster{mesh}, InputError);
  mesh = textured_square();
  mesh.textures.clear();
  mesh.corner_uvs.clear();
  mesh.triangle_textures.clear();
  EXPECT_EQ(resolve_appearance(mesh, AppearanceChoice::kAuto), Appearance::kProcedural);
  EXPECT_THROW(resolve_appearance(mesh, AppearanceChoice::kTexture), InputError);
}

TEST(Texture, LoaderReadsUvsAndAPngTextureBesideTheMesh) {
  // An OBJ square with a material whose diffuse map is a PNG next to it, and one whose map is a
  // JPEG (not decoded: the mesh loads untextured and says why).
  TempDir dir;
  const TriangleMesh square = textured_square();
  RgbaImage rgba;
  rgba.width = rgba.height = 16;
  for (std::size_t i = 0; i < 256; ++i) {
    for (std::size_t c = 0; c < 3; ++c) rgba.pixels.push_back(square.textures[0].rgb[3 * i + c]);
    rgba.pixels.push_back(i % 3 == 0 ? 0 : 255);  // alpha is dropped, not composited
  }
  write_png(dir.file("blocks.png"), rgba);
  const std::string obj =
      "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl m\n"
      "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n";
  testing::write_text(dir.file("png.mtl"), "newmtl m\nKd 1 1 1\nmap_Kd blocks.png\n");
  testing::write_text(dir.file("png.obj"), "mtllib png.mtl\n" + obj);
  const TriangleMesh mesh = load_mesh(dir.file("png.obj"));
  ASSERT_TRUE(mesh.has_texture()) << mesh.texture_note;
  ASSERT_EQ(mesh.textures.size(), 1u);
  EXPECT_EQ(mesh.textures[0].rgb, square.textures[0].rgb);
  EXPECT_EQ(mesh.vertices.size(), 4u);
  ASSERT_EQ(mesh.corner_uvs.size(), 2u);
  // Corner uvs follow the corners: uv = (x + 1) / 2, (y + 1) / 2 at every corner.
  for (std::size_t t = 0; t < 2; ++t)
    for (std::size_t k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = mesh.vertices[static_cast<std::size_t>(mesh.triangles[t][k])];
      EXPECT_EQ(mesh.corner_uvs[t][k], Eigen::Vector2f((p.x() + 1) / 2, (p.y() + 1) / 2));
    }

  testing::write_text(dir.file("photo.jpg"), "\xff\xd8\xff\xe0 not really a jpeg");
  testing::write_text(dir.file("jpg.mtl"), "newmtl m\nmap_Kd photo.jpg\n");
  testing::write_text(dir.file("jpg.obj"), "mtllib jpg.mtl\n" + obj);
  const TriangleMesh untextured = load_mesh(dir.file("jpg.obj"));
  EXPECT_FALSE(untextured.has_texture());
  EXPECT_NE(untextured.texture_note.find("photo.jpg"), std::string::npos)
      << untextured.texture_note;
  EXPECT_NE(untextured.texture_note.find("cannot decode"), std::string::npos)
      << untextured.texture_note;
  EXPECT_EQ(resolve_appearance(untextured, AppearanceChoice::kAuto), Appearance::kProcedural);
}

// The square's texture as an uncompressed 24-bit TGA written byte by byte (header of the TGA
// specification, BGR texels), top-left origin or bottom-left (rows stored bottom up).
std::string tga_of(const TextureImage& t, bool top_left) {
  std::string bytes(18, '\0');
  bytes[2] = 2;  // uncompressed true-colour
  bytes[12] = static_cast<char>(t.width & 0xff);
  bytes[13] = static_cast<char>(t.width >> 8);
  bytes[14] = static_cast<char>(t.height & 0xff);
  bytes[15] = static_cast<char>(t.height >> 8);
  bytes[16] = 24;
  bytes[17] = top_left ? 0x20 : 0x00;
  for (int row = 0; row < t.height; ++row) {
    const int y = top_left ? row : t.height - 1 - row;
    for (int x = 0; x < t.width; ++x) {
      const std::size_t i = 3 * (static_cast<std::size_t>(y) * t.width + x);
      for (const std::size_t c : {2u, 1u, 0u}) bytes.push_back(static_cast<char>(t.rgb[i + c]));
    }
  }
  return bytes;
}

TEST(Texture, LoaderDecodesTgaAndJpegTextures) {
  TempDir dir;
  const TriangleMesh square = textured_square();
  const std::string obj =
      "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl m\n"
      "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n";
  const auto load_with = [&](const std::string& image, const std::string& bytes) {
    testing::write_text(dir.file(image), bytes);
    testing::write_text(dir.file(image + ".mtl"), "newmtl m\nmap_Kd " + image + "\n");
    testing::write_text(dir.file(image + ".obj"), "mtllib " + image + ".mtl\n" + obj);
    return load_mesh(dir.file(image + ".obj"));
  };
  // TGA, both row orders: lossless, so the texels are the square's exactly.
  for (const bool top_left : {true, false}) {
    const TriangleMesh mesh =
        load_with(top_left ? "top.tga" : "bottom.tga", tga_of(square.textures[0], top_left));
    ASSERT_TRUE(mesh.has_texture()) << mesh.texture_note;
    EXPECT_EQ(mesh.textures[0].width, 16);
    EXPECT_EQ(mesh.textures[0].rgb, square.textures[0].rgb) << "top-left origin " << top_left;
  }
  // JPEG from stb_image_write at quality 100 (no chroma subsampling; the 8x8 colour blocks lie on
  // the DCT blocks), decoded by stb_image: within a few levels of every texel.
  std::string jpeg;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
  };
  ASSERT_NE(stbi_write_jpg_to_func(append, &jpeg, 16, 16, 3, square.textures[0].rgb.data(), 100),
            0);
  const TriangleMesh mesh = load_with("photo.jpg", jpeg);
  ASSERT_TRUE(mesh.has_texture()) << mesh.texture_note;
  ASSERT_EQ(mesh.textures[0].rgb.size(), square.textures[0].rgb.size());
  for (std::size_t i = 0; i < mesh.textures[0].rgb.size(); ++i)
    EXPECT_NEAR(mesh.textures[0].rgb[i], square.textures[0].rgb[i], 4) << "byte " << i;
  EXPECT_EQ(resolve_appearance(mesh, AppearanceChoice::kAuto), Appearance::kTexture);
}

TEST(Texture, WeldingKeepsTheUvsOfASeam) {
  // Two triangles share an edge by position but not by uv (a seam): the vertices weld, each
  // triangle keeps its corner uvs; a degenerate triangle is dropped with its uvs.
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 2, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 0, 6}, {3, 5, 4}};
  mesh.corner_uvs = {{Eigen::Vector2f(0, 0), {0.5f, 0}, {0, 0.5f}},
                     {Eigen::Vector2f(9, 9), {9, 9}, {9, 9}},
                     {Eigen::Vector2f(0.9f, 0.1f), {1, 1}, {0.6f, 0.6f}}};
  mesh.triangle_textures = {0, 0, 0};
  mesh.textures = textured_square().textures;
  const TriangleMesh welded = weld_and_clean(mesh);
  EXPECT_EQ(welded.vertices.size(), 4u);
  ASSERT_EQ(welded.triangles.size(), 2u);
  ASSERT_TRUE(welded.has_texture());
  EXPECT_EQ(welded.corner_uvs[0], mesh.corner_uvs[0]);
  EXPECT_EQ(welded.corner_uvs[1], mesh.corner_uvs[2]);
  EXPECT_EQ(welded.triangles[1][0], welded.triangles[0][1]);  // welded: the shared corner
}

TEST(ProceduralTexture, ASurfacePointHasTheSameColourInEveryView) {
  // The pixel (320, 240) of a camera with its principal point at that pixel's centre looks along
  // the optical axis; look_at(C, P) puts P on it. Two views of the same point P from different
  // sides of its normal give the colour computed by hand from ProceduralTexture::colour(P).
  const TriangleMesh mesh = normalize_mesh(builtin_shape("sphere")).mesh;
  const MeshRayCaster caster(mesh);
  CameraIntrinsics camera;
  camera.cx = 320.5;
  camera.cy = 240.5;
  const RenderOptions options;
  const ProceduralTexture texture(options.procedural);
  const Eigen::Vector3d light = options.light_direction.normalized();
  int distinct = 0;
  Eigen::Vector3f previous(-1, -1, -1);
  for (const std::size_t t : {100u, 1234u, 2500u, 4000u}) {
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d a = mesh.vertices[tri[0]], b = mesh.vertices[tri[1]],
                          c = mesh.vertices[tri[2]];
    const Eigen::Vector3d point = 0.2 * a + 0.5 * b + 0.3 * c;
    Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
    if (normal.dot(point) < 0) normal = -normal;
    const Eigen::Vector3d side = normal.unitOrthogonal();
    const Eigen::Vector3f albedo = texture.colour(point);
    const double intensity = 0.3 + 0.7 * std::max(0.0, normal.dot(light));
    for (const double s : {0.4, -0.4}) {
      const CameraPose pose = look_at(point + 2.5 * (normal + s * side).normalized(), point);
      const RgbaImage image = render_image(caster, camera, pose, options);
      const std::uint8_t* rgba = image.at(320, 240);
      for (int ch = 0; ch < 3; ++ch)
        EXPECT_NEAR(rgba[ch], std::lround(255 * intensity * albedo[ch]), 1)
            << "triangle " << t << " side " << s << " channel " << ch;
    }
    distinct += (albedo - previous).cwiseAbs().maxCoeff() > 0.05f ? 1 : 0;
    previous = albedo;
  }
  EXPECT_EQ(distinct, 4);  // the points do not all have one colour
}

TEST(ProceduralTexture, IsSeededAndHasStrongLocalContrast) {
  ProceduralTextureOptions options;
  const ProceduralTexture texture(options);
  EXPECT_EQ(texture.colour({0.3, -0.2, 0.7}), ProceduralTexture(options).colour({0.3, -0.2, 0.7}));
  options.seed = 2;
  const ProceduralTexture other(options);
  // Over random points of the unit cube: every channel spreads over [0, 1], and points 0.05 apart
  // (a fifth of a first-octave cell) differ visibly on average.
  Random random(5);
  double sum[3] = {0, 0, 0}, squares[3] = {0, 0, 0}, neighbour = 0, seeds = 0;
  constexpr int kPoints = 2000;
  for (int k = 0; k < kPoints; ++k) {
    const Eigen::Vector3d p(2 * random.uniform() - 1, 2 * random.uniform() - 1,
                            2 * random.uniform() - 1);
    const Eigen::Vector3f c = texture.colour(p);
    for (int ch = 0; ch < 3; ++ch) {
      sum[ch] += c[ch];
      squares[ch] += c[ch] * c[ch];
    }
    const Eigen::Vector3d step =
        0.05 *
        Eigen::Vector3d(random.uniform() - 0.5, random.uniform() - 0.5, random.uniform() - 0.5)
            .normalized();
    neighbour += (texture.colour(p + step) - c).cwiseAbs().sum() / 3;
    seeds += (other.colour(p) - c).cwiseAbs().sum() / 3;
  }
  for (int ch = 0; ch < 3; ++ch) {
    const double mean = sum[ch] / kPoints;
    const double sd = std::sqrt(squares[ch] / kPoints - mean * mean);
    EXPECT_NEAR(mean, 0.5, 0.1) << ch;
    EXPECT_GT(sd, 0.2) << ch;
  }
  EXPECT_GT(neighbour / kPoints, 0.05);
  EXPECT_GT(seeds / kPoints, 0.2);
}

}  // namespace
}  // namespace osvp
