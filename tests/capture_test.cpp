// Simulated capture: the ray caster against analytic geometry and brute force, vertex colours,
// the transforms.json schema, PNG files and `osvp capture` end to end.
#include <gtest/gtest.h>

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
  const MeshRayCaster caster(normalize_mesh(builtin_shape("sphere")).mesh);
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
    EXPECT_GE(hit->t, t_at(1) - 1e-12) << r;
    EXPECT_LE(hit->t, t_at(inscribed) + 1e-12) << r;
    // The reported triangle and barycentrics give the hit point.
    const auto& tri = caster.mesh().triangles[static_cast<std::size_t>(hit->triangle)];
    const auto& vs = caster.mesh().vertices;
    const Eigen::Vector3d point =
        (1 - hit->u - hit->v) * vs[tri[0]] + hit->u * vs[tri[1]] + hit->v * vs[tri[2]];
    EXPECT_LT((point - (o + hit->t * d)).norm(), 1e-12);
  }
  // A ray that misses, and one stopped by t_max.
  EXPECT_FALSE(caster.intersect({0, 0, 3}, {0, 1, 0}));
  EXPECT_FALSE(caster.intersect({0, 0, 3}, {0, 0, -1}, 1.5));
  EXPECT_TRUE(caster.intersect({0, 0, 3}, {0, 0, -1}, 2.5));
}

TEST(RayCaster, HierarchyFindsWhatBruteForceFinds) {
  // The mug has concave parts and thin walls: near and far hits, many overlapping boxes.
  const MeshRayCaster caster(normalize_mesh(builtin_shape("default")).mesh);
  EXPECT_GT(caster.num_nodes(), 100);
  Random random(9);
  int hits = 0;
  for (int r = 0; r < 3000; ++r) {
    const Eigen::Vector3d o = (1.2 + 2 * random.uniform()) *
                              Eigen::Vector3d(2 * random.uniform() - 1, 2 * random.uniform() - 1,
                                              2 * random.uniform() - 1)
                                  .normalized();
    const Eigen::Vector3d target(random.uniform() - 0.5, random.uniform() - 0.5,
                                 random.uniform() - 0.5);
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
  // Without colours: the neutral grey. With the headlight: brighter where the surface faces the
  // camera.
  TriangleMesh grey = mesh;
  grey.vertex_colors.clear();
  const RgbaImage grey_image = render_image(MeshRayCaster(grey), camera, pose);
  EXPECT_EQ(grey_image.at(rx, ry)[0], static_cast<std::uint8_t>(std::lround(0.7 * expected)));
  RenderOptions headlight;
  headlight.lighting = Lighting::kHeadlight;
  const RgbaImage lit = render_image(caster, camera, pose, headlight);
  EXPECT_GE(lit.at(rx, ry)[0], 250);
  EXPECT_EQ(lit.at(rx, ry)[1], 0);
}

TEST(RayCaster, ImagesDoNotDependOnTheThreadCount) {
  const MeshRayCaster caster(normalize_mesh(builtin_shape("default")).mesh);
  RenderOptions one, three;
  one.threads = 1;
  three.threads = 3;
  CameraIntrinsics small;
  small = rescale_intrinsics(small, 160, 120);
  const CameraPose pose = look_at({1.5, -2, 1.8});
  EXPECT_TRUE(render_image(caster, small, pose, one) == render_image(caster, small, pose, three));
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
  EXPECT_EQ(files_under(dir.file("data")),
            (std::set<std::string>{".osvp-output", "images/", "images/view_000.png",
                                   "images/view_001.png", "images/view_002.png",
                                   "transforms.json"}));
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
  EXPECT_EQ(files_under(dir.file("plan")),
            (std::set<std::string>{".osvp-output", "images/", "images/view_000.png",
                                   "images/view_001.png", "images/view_002.png",
                                   "transforms.json"}));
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

}  // namespace
}  // namespace osvp
