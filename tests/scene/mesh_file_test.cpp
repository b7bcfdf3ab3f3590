// Meshes from files: what Assimp reads becomes the harness mesh, and every way a file can fail
// the check's needs is reported at the scene's `file` key, naming the file and the reason.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scene/mesh_file.h"
#include "scene_test_support.h"

namespace shadecheck::scene {
namespace {

using testing::edited;
using testing::SceneDir;
using testing::shown;
using Lines = std::vector<std::string>;

// A unit square in the xy plane as one quad, with one normal for its four corners.
constexpr std::string_view kQuad =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\n";
constexpr std::string_view kQuadWithoutNormals = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";

std::string mesh_scene(std::string_view geometry_keys) {
  return edited("shape = \"cube\"", "shape = \"mesh\"\n" + std::string(geometry_keys));
}

TEST(MeshFile, QuadIsTriangulatedWithTheFilesNormals) {
  SceneDir dir;
  dir.write("quad.obj", kQuad);
  const auto scene = dir.read(mesh_scene("file = \"quad.obj\""));
  ASSERT_TRUE(scene) << ::testing::PrintToString(shown(dir.diags));
  EXPECT_EQ(scene->geometry.shape, Shape::Mesh);
  ASSERT_TRUE(scene->geometry.file_mesh);
  const Mesh& mesh = *scene->geometry.file_mesh;
  EXPECT_EQ(mesh.positions.size(), 4u);  // the two triangles share two corners
  EXPECT_EQ(mesh.indices.size(), 6u);
  for (const glm::vec3& n : mesh.normals) EXPECT_EQ(n, glm::vec3(0.0f, 0.0f, 1.0f));
}

TEST(MeshFile, NormalsCanBeComputedFlatOrSmooth) {
  SceneDir dir;
  dir.write("bare.obj", kQuadWithoutNormals);
  for (const std::string_view normals : {"flat", "smooth"}) {
    const auto scene =
        dir.read(mesh_scene("file = \"bare.obj\"\nnormals = \"" + std::string(normals) + "\""));
    ASSERT_TRUE(scene) << normals;
    for (const glm::vec3& n : scene->geometry.file_mesh->normals)
      EXPECT_NEAR(n.z, 1.0f, 1e-6f) << normals;  // the square faces +z, counter-clockwise
  }
}

TEST(MeshFile, EachProblemIsReportedAtTheFileKey) {
  SceneDir dir;
  dir.write("bare.obj", kQuadWithoutNormals);
  dir.write("garbage.obj", "this is not a mesh\n\x01\x02 at all {{{\n");
  dir.write("lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n");
  dir.write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n");
  const auto message = [&](std::string_view file) {
    dir.read(mesh_scene("file = \"" + std::string(file) + "\""));
    return shown(dir.diags);
  };
  EXPECT_EQ(message("missing.obj"),
            Lines{"6:8 scene-mesh-file geometry.file: mesh file 'missing.obj' does not exist"});
  EXPECT_EQ(message("bare.obj"),
            Lines{"6:8 scene-mesh-file geometry.file: mesh file 'bare.obj' has no vertex normals "
                  "(set geometry.normals = \"smooth\" or \"flat\" to compute them)"});
  EXPECT_EQ(message("lines.obj").size(), 1u);
  EXPECT_NE(message("lines.obj")[0].find("scene-mesh-file"), std::string::npos);
  EXPECT_EQ(message("garbage.obj").size(), 1u);
  EXPECT_NE(message("garbage.obj")[0].find("scene-mesh-file"), std::string::npos);
  EXPECT_EQ(message("nan.obj").size(), 1u);
  EXPECT_NE(message("nan.obj")[0].find("not finite"), std::string::npos);
}

TEST(MeshFile, TooManyVerticesIsRefused) {
  // A strip of separate triangles, each with its own three vertices: 65,538 vertices in all.
  std::string obj;
  const std::size_t triangles = kMaxMeshVertices / 3 + 1;
  for (std::size_t t = 0; t < triangles; ++t)
    obj += "v " + std::to_string(t) + " 0 0\nv " + std::to_string(t) + " 1 0\nv " +
           std::to_string(t) + ".5 0 1\n";
  obj += "vn 0 1 0\n";
  for (std::size_t t = 0; t < triangles; ++t)
    obj += "f " + std::to_string(3 * t + 1) + "//1 " + std::to_string(3 * t + 2) + "//1 " +
           std::to_string(3 * t + 3) + "//1\n";
  SceneDir dir;
  dir.write("big.obj", obj);
  const auto lines = (dir.read(mesh_scene("file = \"big.obj\"")), shown(dir.diags));
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("more than 65536 vertices"), std::string::npos) << lines[0];
}

TEST(MeshFile, KeysOfOtherShapesDoNotApply) {
  SceneDir dir;
  dir.write("quad.obj", kQuad);
  dir.read(mesh_scene("file = \"quad.obj\"\ndivisions = 4"));
  EXPECT_EQ(shown(dir.diags),
            Lines{"7:13 scene-inapplicable-key geometry.divisions: only a sphere has divisions"});
  dir.read(edited("shape = \"cube\"", "shape = \"cube\"\nfile = \"quad.obj\""));
  EXPECT_EQ(shown(dir.diags),
            Lines{"6:8 scene-inapplicable-key geometry.file: only a mesh is read from a file"});
  dir.read(mesh_scene(""));
  EXPECT_EQ(shown(dir.diags),
            Lines{"4:1 scene-missing-field missing required field 'geometry.file'"});
}

}  // namespace
}  // namespace shadecheck::scene
