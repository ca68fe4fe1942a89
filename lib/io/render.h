#pragma once
/// Pictures of a motion: the figure in its scene, ray-traced with Embree (collision/ray_caster.h) on the same
/// obstacles the collision queries use, as a filmstrip of evenly spaced moments (the paper's Figures 7 and 8)
/// or a single frame. Shapes are shown as their circumscribing polyhedra.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scene/problem.h"

namespace anthroplan {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< row-major from the top, 3 bytes per pixel
};

struct RenderSettings {
  int frames = 6;             ///< moments of the filmstrip, evenly spaced in time, first and last included
  int width = 480;            ///< of one frame (pixels)
  int height = 480;
  double at = -1.0;           ///< in [0, 1]: a single frame at this fraction of the motion's duration
  int supersampling = 2;      ///< rays per pixel along each axis (anti-aliasing)
};

/// The camera frames every moment the same way: it looks at the box that the figure sweeps over the whole
/// motion from the front-right and above (the figure's start frame: x forward, z up), and cuts away whatever
/// lies between it and that box (walls, ceilings), so that the figure is always in view. Deterministic.
/// @throws std::invalid_argument for an empty trajectory or settings out of range.
Image render_motion(const Problem& problem, const std::vector<Eigen::VectorXd>& trajectory, const RenderSettings& settings);

/// The configuration at fraction u in [0, 1] of the trajectory's duration at the joints' velocity limits,
/// interpolated linearly between points (as the record's trajectory is meant).
Eigen::VectorXd configuration_at(const Figure& figure, const std::vector<Eigen::VectorXd>& trajectory, double u);

/// Writes `image` as PNG, atomically. @throws std::runtime_error when it cannot.
void write_png(const Image& image, const std::string& path);

}  // namespace anthroplan
