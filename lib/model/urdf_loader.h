#pragma once
/// Loading figures from URDF (urdfdom) with disabled collision pairs from SRDF.
#include <string>
#include <vector>

#include "model/figure.h"

namespace anthroplan {

struct FigureSource {
  std::string urdf_path;
  std::string srdf_path;                   ///< optional
  BaseSpec base;                           ///< virtual base joints in front of the root
  std::vector<std::string> package_paths;  ///< searched for package:// meshes after the URDF's directories
};

/// Loads a figure. Joint order: base joints, then the URDF's joints depth first, children in document order.
/// @throws InputError with file, line and what was expected: missing file, malformed XML, a joint type other
///         than revolute/continuous/prismatic/fixed (floating and planar included), a non-finite number, a
///         non-positive dimension, a length beyond 1e4 m, inverted limits, a missing collision mesh, an unknown
///         mimic leader, XML nested deeper than 64 levels, a link with two parent joints, joints in a cycle, an
///         SRDF for another robot (its robot name). Names in the SRDF that the URDF lacks are ignored and, with
///         `warnings`, counted there in one line.
Figure load_figure(const FigureSource& source, std::vector<std::string>* warnings = nullptr);

/// Resolves a URDF mesh filename (relative, absolute, file://, package://pkg/path, package:///path): the
/// URDF's directory and its parents first, then each package path. Returns "" when not found.
std::string resolve_mesh_path(const std::string& filename, const std::string& urdf_path,
                              const std::vector<std::string>& package_paths);

}  // namespace anthroplan
