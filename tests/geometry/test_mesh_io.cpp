#include <gtest/gtest.h>

#include <cstring>

#include "core/error.h"
#include "geometry/mesh_io.h"
#include "test_support.h"

namespace anthroplan {
namespace {

using test::TempDir;

std::string binary_stl(const TriangleMesh& m, size_t claimed = 0, size_t written = ~size_t{0}) {
  std::string out(80, ' ');
  const uint32_t n = static_cast<uint32_t>(claimed ? claimed : m.triangles.size());
  out.append(reinterpret_cast<const char*>(&n), 4);
  for (size_t t = 0; t < std::min(written, m.triangles.size()); ++t) {
    float rec[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) rec[3 + 3 * k + a] = static_cast<float>(m.vertices[m.triangles[t][k]][a]);
    out.append(reinterpret_cast<const char*>(rec), sizeof rec);
    out.append(2, '\0');
  }
  return out;
}

TriangleMesh unit_box() { return circumscribing_polyhedron(Shape::box(Vec3(1, 2, 3))); }

TEST(LoadMesh, BinaryStlBecomesAClosedIndexedMesh) {
  TempDir dir;
  const TriangleMesh m = load_mesh(dir.file("box.stl", binary_stl(unit_box())));
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_TRUE(m.is_closed());
}

TEST(LoadMesh, BinaryStlWhoseHeaderStartsWithSolidIsStillBinary) {
  TempDir dir;
  std::string bytes = binary_stl(unit_box());
  std::memcpy(bytes.data(), "solid exported", 14);
  EXPECT_EQ(load_mesh(dir.file("box.stl", bytes)).triangles.size(), 12u);
}

TEST(LoadMesh, AsciiStlAndScale) {
  TempDir dir;
  const std::string path = dir.file("tri.stl",
                                    "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
                                    "   vertex 0 1 0\n  endloop\n endfacet\nendsolid t\n");
  const TriangleMesh m = load_mesh(path, Vec3(2, 3, 4));
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_DOUBLE_EQ(m.vertices[1].x(), 2.0);
  EXPECT_DOUBLE_EQ(m.vertices[2].y(), 3.0);
  EXPECT_FALSE(m.is_closed());
}

TEST(LoadMesh, ObjWithQuadsAndNegativeIndices) {
  TempDir dir;
  const std::string path = dir.file("quad.obj", "# quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf -4 -3 -2 -1\n");
  EXPECT_EQ(load_mesh(path).triangles.size(), 2u);
}

TEST(LoadMesh, Off) {
  TempDir dir;
  const std::string path = dir.file("t.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
  EXPECT_EQ(load_mesh(path).triangles.size(), 2u);
}

TEST(LoadMesh, BaxterCollisionMeshesLoadAndMostAreClosed) {
  for (const char* name : {"base/pedestal_link_collision_1.stl", "base/pedestal_link_collision_2.stl",
                           "torso/base_link_collision_2.stl", "torso/base_link_collision_3.stl",
                           "torso/base_link_collision_7.stl"}) {
    const TriangleMesh m = load_mesh(test::kData + "/external/baxter/meshes/" + name);
    EXPECT_TRUE(m.is_closed()) << name;
  }
  // Two torso meshes have cracks (the first: 226 unmatched edges): the collision world uses their convex hulls.
  const TriangleMesh torso = load_mesh(test::kData + "/external/baxter/meshes/torso/base_link_collision_1.stl");
  EXPECT_EQ(torso.triangles.size(), 731u);
  EXPECT_FALSE(torso.is_closed());
  EXPECT_FALSE(load_mesh(test::kData + "/external/baxter/meshes/torso/base_link_collision_6.stl").is_closed());
}

void expect_input_error(const std::string& path, const std::string& fragment) {
  try {
    load_mesh(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(LoadMesh, BadFilesGiveClearErrors) {
  TempDir dir;
  expect_input_error(dir.path() + "/missing.stl", "cannot open");
  expect_input_error(dir.file("short.stl", binary_stl(unit_box(), 12, 3)), "truncated binary STL");
  expect_input_error(dir.file("tiny.stl", std::string(40, 'x')), "truncated binary STL");
  expect_input_error(dir.file("bad.stl", "solid x\n facet normal 0 0 1\n outer loop\n vertex 0 zero 0\n"), "vertex");
  expect_input_error(dir.file("nan.obj", "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "non-finite");
  expect_input_error(dir.file("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"), "out of range");
  expect_input_error(dir.file("mesh.dae", "<COLLADA/>"), "unsupported mesh format");
  expect_input_error(dir.file("empty.obj", "# nothing\n"), "no (non-degenerate) triangles");
}

}  // namespace
}  // namespace anthroplan
