#pragma once
/// Reading collision meshes: STL (binary and ASCII), Wavefront OBJ, OFF. Identical vertices are merged so that a
/// closed STL becomes a closed indexed mesh; zero-area triangles are dropped.
#include <string>

#include "geometry/shape.h"

namespace anthroplan {

/// Loads the mesh at `path` with every vertex multiplied componentwise by `scale`.
/// @throws InputError naming the file (and line for text formats) for a missing, truncated or malformed file,
///         a non-finite coordinate, an out-of-range index, or a mesh with no triangles.
TriangleMesh load_mesh(const std::string& path, const Vec3& scale = Vec3::Ones());

}  // namespace anthroplan
