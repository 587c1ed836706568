// Textures: rendered texel colours, texture data checks, and the mesh loader reading UVs and
// PNG, TGA and JPEG textures.
#include <gtest/gtest.h>
#include <stb_image_write.h>

#include <cmath>
#include <filesystem>

#include "analysis/capture/capture.hpp"
#include "analysis/capture/png_image.hpp"
#include "analysis/capture/ray_caster.hpp"
#include "instances/base/error.hpp"
#include "instances/mesh/mesh_loader.hpp"
#include "instances/mesh/normalization.hpp"
#include "tests/capture_test_support.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

namespace fs = std::filesystem;
using testing::pixel_is_clear;
using testing::TempDir;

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

}  // namespace
}  // namespace osvp
