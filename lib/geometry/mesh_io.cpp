#include "geometry/mesh_io.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "geometry/shape.h"

namespace anthroplan {

namespace {

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

/// Builds an indexed mesh from a triangle soup, merging bit-identical vertices and dropping degenerate faces.
class MeshBuilder {
 public:
  int vertex(const Vec3& v) {
    const auto key = std::array<double, 3>{v.x(), v.y(), v.z()};
    auto it = index_.find(key);
    if (it != index_.end()) return it->second;
    const int id = static_cast<int>(mesh_.vertices.size());
    mesh_.vertices.push_back(v);
    index_.emplace(key, id);
    return id;
  }
  void triangle(int a, int b, int c) {
    if (a == b || b == c || a == c) return;
    const Vec3& A = mesh_.vertices[a];
    if ((mesh_.vertices[b] - A).cross(mesh_.vertices[c] - A).squaredNorm() == 0.0) return;
    mesh_.triangles.push_back({a, b, c});
  }
  /// The mesh, without vertices that no triangle uses.
  TriangleMesh take() {
    std::vector<int> remap(mesh_.vertices.size(), -1);
    TriangleMesh out;
    for (auto& t : mesh_.triangles)
      for (int& v : t) {
        if (remap[v] < 0) {
          remap[v] = static_cast<int>(out.vertices.size());
          out.vertices.push_back(mesh_.vertices[v]);
        }
        v = remap[v];
      }
    out.triangles = std::move(mesh_.triangles);
    return out;
  }

 private:
  TriangleMesh mesh_;
  std::map<std::array<double, 3>, int> index_;
};

/// Reads three coordinates; strtod accepts "nan" and "inf" so that they are reported as non-finite.
bool read_xyz(std::istringstream& in, double& x, double& y, double& z) {
  double* out[3] = {&x, &y, &z};
  for (double* o : out) {
    std::string tok;
    if (!(in >> tok)) return false;
    char* end = nullptr;
    *o = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0') return false;
  }
  return true;
}

Vec3 checked_point(const std::string& path, int line, double x, double y, double z, const Vec3& scale) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
    throw InputError(path, line, "non-finite vertex coordinate");
  return Vec3(x, y, z).cwiseProduct(scale);
}

TriangleMesh read_binary_stl(const std::string& path, const std::string& bytes, const Vec3& scale) {
  if (bytes.size() < 84) throw InputError(path, 0, "truncated binary STL: " + std::to_string(bytes.size()) +
                                                       " bytes, the header alone needs 84");
  uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  const uint64_t expected = 84ull + 50ull * count;
  if (bytes.size() < expected)
    throw InputError(path, 0, "truncated binary STL: header says " + std::to_string(count) + " triangles (" +
                                  std::to_string(expected) + " bytes), file has " + std::to_string(bytes.size()));
  MeshBuilder b;
  for (uint32_t t = 0; t < count; ++t) {
    const char* rec = bytes.data() + 84 + 50ull * t + 12;  // skip the normal
    int id[3];
    for (int k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, rec + 12 * k, 12);
      id[k] = b.vertex(checked_point(path, 0, xyz[0], xyz[1], xyz[2], scale));
    }
    b.triangle(id[0], id[1], id[2]);
  }
  return b.take();
}

TriangleMesh read_ascii_stl(const std::string& path, const std::string& text, const Vec3& scale) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0, in_facet = 0;
  int ids[3];
  // Where the reader is: outside a solid, in a solid, in a facet before its loop, in the loop, after the
  // loop before 'endfacet'. Each keyword is taken where the grammar puts it, and the file must end outside
  // every solid: a file cut short is an error, not the facets before the cut.
  enum class At { outside, solid, facet, loop, looped } at = At::outside;
  bool any_solid = false;
  auto expect = [&](bool ok, const std::string& word, const char* expected) {
    if (!ok) throw InputError(path, line_no, "unexpected '" + word.substr(0, 40) + "' in ASCII STL (expected " + expected + ")");
  };
  auto expected_here = [&]() {
    switch (at) {
      case At::outside: return "'solid'";
      case At::solid: return "'facet' or 'endsolid'";
      case At::facet: return "'outer loop'";
      case At::loop: return "'vertex' or 'endloop'";
      case At::looped: return "'endfacet'";
    }
    return "";
  };
  MeshBuilder b;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    std::string word;
    if (!(ls >> word)) continue;
    if (word == "vertex") {
      expect(at == At::loop, word, expected_here());
      double x, y, z;
      if (!read_xyz(ls, x, y, z)) throw InputError(path, line_no, "expected 'vertex x y z'");
      if (in_facet >= 3) throw InputError(path, line_no, "more than 3 vertices in a facet");
      ids[in_facet++] = b.vertex(checked_point(path, line_no, x, y, z, scale));
    } else if (word == "endloop") {
      expect(at == At::loop, word, expected_here());
      if (in_facet != 3) throw InputError(path, line_no, "facet with " + std::to_string(in_facet) + " vertices, expected 3");
      b.triangle(ids[0], ids[1], ids[2]);
      in_facet = 0;
      at = At::looped;
    } else if (word == "solid") {
      expect(at == At::outside, word, expected_here());
      at = At::solid;
      any_solid = true;
    } else if (word == "facet") {
      expect(at == At::solid, word, expected_here());
      at = At::facet;
    } else if (word == "outer") {
      std::string loop;
      expect(at == At::facet && (ls >> loop) && loop == "loop", word, expected_here());
      at = At::loop;
    } else if (word == "endfacet") {
      expect(at == At::looped, word, expected_here());
      at = At::solid;
    } else if (word == "endsolid") {
      expect(at == At::solid, word, expected_here());
      at = At::outside;
    } else {
      throw InputError(path, line_no, "unexpected '" + word.substr(0, 40) + "' in ASCII STL (expected " + expected_here() + ")");
    }
  }
  if (at != At::outside || !any_solid)
    throw InputError(path, line_no, std::string("ASCII STL ends early (expected ") + expected_here() + ")");
  return b.take();
}

TriangleMesh read_obj(const std::string& path, const std::string& text, const Vec3& scale) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  std::vector<int> ids;  // OBJ vertex (1-based) -> builder id
  MeshBuilder b;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    std::string word;
    if (!(ls >> word) || word[0] == '#') continue;
    if (word == "v") {
      double x, y, z;
      if (!read_xyz(ls, x, y, z)) throw InputError(path, line_no, "expected 'v x y z'");
      ids.push_back(b.vertex(checked_point(path, line_no, x, y, z, scale)));
    } else if (word == "f") {
      std::vector<int> face;
      std::string tok;
      while (ls >> tok) {
        const std::string index = tok.substr(0, tok.find('/'));
        char* end = nullptr;
        const long v_long = std::strtol(index.c_str(), &end, 10);
        if (index.empty() || *end != '\0' || v_long > 1'000'000'000 || v_long < -1'000'000'000)
          throw InputError(path, line_no, "bad face index '" + tok + "'");
        int v = static_cast<int>(v_long);
        if (v < 0) v = static_cast<int>(ids.size()) + 1 + v;
        if (v < 1 || v > static_cast<int>(ids.size()))
          throw InputError(path, line_no, "face index " + tok + " out of range (" + std::to_string(ids.size()) + " vertices)");
        face.push_back(ids[v - 1]);
      }
      if (face.size() < 3) throw InputError(path, line_no, "face with fewer than 3 vertices");
      for (size_t k = 1; k + 1 < face.size(); ++k) b.triangle(face[0], face[k], face[k + 1]);
    }
    // Other OBJ statements (vn, vt, g, o, s, usemtl, mtllib) do not change the geometry.
  }
  return b.take();
}

TriangleMesh read_off(const std::string& path, const std::string& text, const Vec3& scale) {
  std::istringstream in(text);
  std::string magic;
  in >> magic;
  if (magic != "OFF") throw InputError(path, 1, "expected 'OFF' header");
  long nv = -1, nf = -1, ne = 0;
  if (!(in >> nv >> nf >> ne) || nv < 0 || nf < 0) throw InputError(path, 2, "expected vertex and face counts");
  std::vector<int> ids;
  MeshBuilder b;
  for (long i = 0; i < nv; ++i) {
    double x, y, z;
    std::string line;
    std::istringstream ls;
    do { if (!std::getline(in, line)) break; } while (line.find_first_not_of(" \t\r") == std::string::npos);
    ls.str(line);
    if (!read_xyz(ls, x, y, z)) throw InputError(path, 0, "truncated or malformed OFF: vertex " + std::to_string(i));
    ids.push_back(b.vertex(checked_point(path, 0, x, y, z, scale)));
  }
  for (long f = 0; f < nf; ++f) {
    int n;
    if (!(in >> n) || n < 3 || n > nv) throw InputError(path, 0, "truncated or bad OFF face " + std::to_string(f));
    std::vector<int> face(n);
    for (int k = 0; k < n; ++k) {
      if (!(in >> face[k]) || face[k] < 0 || face[k] >= nv)
        throw InputError(path, 0, "bad index in OFF face " + std::to_string(f));
      face[k] = ids[face[k]];
    }
    std::string rest;
    std::getline(in, rest);  // optional colour
    for (int k = 1; k + 1 < n; ++k) b.triangle(face[0], face[k], face[k + 1]);
  }
  return b.take();
}

}  // namespace

TriangleMesh load_mesh(const std::string& path, const Vec3& scale) {
  if (!scale.allFinite() || (scale.array() == 0).any())
    throw InputError(path, 0, "mesh scale must be finite and non-zero");
  std::ifstream file(path, std::ios::binary);
  if (!std::filesystem::is_regular_file(path) || !file) throw InputError(path, 0, "cannot open mesh file (missing or not a file)");
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const std::string ext = lower_extension(path);
  TriangleMesh mesh;
  if (ext == "stl") {
    // A binary STL may also begin with "solid": decide by the size its triangle count implies.
    bool binary = true;
    if (bytes.size() >= 84) {
      uint32_t count = 0;
      std::memcpy(&count, bytes.data() + 80, 4);
      // ASCII only if it starts with "solid", has a "facet" soon after, and no NUL bytes in its first 1 KiB.
      const std::string head = bytes.substr(0, 1024);
      const bool looks_ascii = bytes.compare(0, 5, "solid") == 0 && head.find("facet") != std::string::npos &&
                               head.find('\0') == std::string::npos;
      binary = (84ull + 50ull * count == bytes.size()) || !looks_ascii;
    } else {
      binary = bytes.compare(0, 5, "solid") != 0;
    }
    mesh = binary ? read_binary_stl(path, bytes, scale) : read_ascii_stl(path, bytes, scale);
  } else if (ext == "obj") {
    mesh = read_obj(path, bytes, scale);
  } else if (ext == "off") {
    mesh = read_off(path, bytes, scale);
  } else {
    throw InputError(path, 0, "unsupported mesh format '." + ext + "' (expected .stl, .obj or .off)");
  }
  if (mesh.triangles.empty()) throw InputError(path, 0, "mesh has no (non-degenerate) triangles");
  for (const Vec3& v : mesh.vertices)
    if (!(v.cwiseAbs().maxCoeff() <= kMaxLength_m))
      throw InputError(path, 0, "a vertex lies beyond 1e4 m (after the scale): not a scene in metres");
  // A negative scale mirrors the mesh: restore outward orientation.
  if (scale.x() * scale.y() * scale.z() < 0)
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  return mesh;
}

}  // namespace anthroplan
