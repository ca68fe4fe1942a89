#include "io/render.h"

#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "collision/ray_caster.h"
#include "core/parallel.h"
#include "io/result_record.h"
#include "metrics/path_metrics.h"
#include "model/kinematics.h"

namespace anthroplan {

namespace {

struct Camera {
  Vec3 eye = Vec3::Zero(), forward = Vec3::UnitX(), right = Vec3::UnitY(), up = Vec3::UnitZ();
  double tan_half_fov = std::tan(20.0 * M_PI / 180.0);  // vertical
  Vec3 centre;                                           // of the region of interest
  double radius = 1.0;                                   // ... and its radius: nearer things are cut away
};

/// The links' meshes in their link frames (empty for links without geometry).
std::vector<TriangleMesh> link_meshes(const Figure& f) {
  std::vector<TriangleMesh> m;
  for (const Link& l : f.links()) m.push_back(surface_mesh(l.collision));
  return m;
}

/// A camera looking at the sphere (centre, radius) from `towards_eye` (unit), close enough to hold it.
Camera look_at(const Vec3& centre, double radius, const Vec3& towards_eye, double aspect) {
  Camera c;
  c.centre = centre;
  c.radius = radius;
  const double fit = std::min(c.tan_half_fov, c.tan_half_fov * aspect);
  const double distance = 1.08 * c.radius / std::sin(std::atan(fit));
  c.eye = c.centre + distance * towards_eye;
  c.forward = -towards_eye;
  c.right = c.forward.cross(Vec3::UnitZ()).normalized();
  c.up = c.right.cross(c.forward);
  return c;
}

double entry(const Camera& c, const Vec3& dir);

/// Frames the box the figure sweeps over `poses`: of sixteen directions around it (eight azimuths from the
/// front-right first, from about 29 degrees above, then from about 58), the one from which the most of the figure's surface is seen unoccluded (sampled vertices
/// at the first, middle and last pose), so that a shelf in front does not hide the figure.
Camera frame_motion(const Figure& f, const std::vector<TriangleMesh>& links, const std::vector<TriangleMesh>& obstacles,
                    const std::vector<Eigen::VectorXd>& poses, double aspect) {
  Aabb box;
  FigureState state;
  for (const Eigen::VectorXd& q : poses) {
    forward_kinematics(f, q, state);
    for (size_t l = 0; l < links.size(); ++l)
      for (const Vec3& v : links[l].vertices) box.extend(link_pose(f, state, static_cast<int>(l)) * v);
  }
  if (box.empty()) box.extend(Vec3::Zero());  // a figure without geometry: look at the origin
  const Vec3 centre = 0.5 * (box.lo + box.hi);
  const double radius = std::max(0.05, 0.5 * (box.hi - box.lo).norm());
  // The figure's start frame: its root body's x axis, levelled, is forward.
  forward_kinematics(f, poses.front(), state);
  Vec3 front = state.X_WB[0].rotation().col(0);
  front.z() = 0;
  front = front.norm() > 1e-6 ? front.normalized() : Vec3::UnitX();
  const Vec3 right = front.cross(Vec3::UnitZ());
  std::vector<Camera> candidates;
  for (double elevation : {0.55, 1.6})  // rise over run: about 29 degrees, then 58 (over walls)
    for (double degrees : {35.0, -35.0, 80.0, -80.0, 125.0, -125.0, 0.0, 180.0}) {
      const double a = degrees * M_PI / 180.0;
      const Vec3 horizontal = std::cos(a) * front + std::sin(a) * right;
      candidates.push_back(look_at(centre, radius, (horizontal + elevation * Vec3::UnitZ()).normalized(), aspect));
    }
  // Visibility samples: every 7th vertex of every link, at five moments.
  std::vector<int> counts(candidates.size(), 0);
  for (size_t m : {size_t(0), poses.size() / 4, poses.size() / 2, 3 * poses.size() / 4, poses.size() - 1}) {
    forward_kinematics(f, poses[m], state);
    std::vector<TriangleMesh> items;
    std::vector<Vec3> samples;
    for (size_t l = 0; l < links.size(); ++l) {
      items.push_back(links[l].transformed(link_pose(f, state, static_cast<int>(l))));
      for (size_t v = 0; v < items.back().vertices.size(); v += 7) samples.push_back(items.back().vertices[v]);
    }
    items.insert(items.end(), obstacles.begin(), obstacles.end());
    const RayCaster rays(items);
    for (size_t c = 0; c < candidates.size(); ++c)
      for (const Vec3& p : samples) {
        const Vec3 d = p - candidates[c].eye;
        const double length = d.norm();
        const Vec3 dir = d / length;
        const RayCaster::Hit h = rays.cast(candidates[c].eye, dir, std::max(0.0, entry(candidates[c], dir)), length + 1e-3);
        counts[c] += h.hit && h.item < static_cast<int>(links.size()) && h.distance > length - 0.02;
      }
  }
  // The first candidate that sees at least 95% of the best count (the preferred views first).
  const int best = *std::max_element(counts.begin(), counts.end());
  for (size_t c = 0; c < candidates.size(); ++c)
    if (counts[c] >= 0.95 * best) return candidates[c];
  return candidates.front();
}

/// Ray parameter where the ray enters the sphere of interest (0 when it starts inside); -1 when it misses.
double entry(const Camera& c, const Vec3& dir) {
  const Vec3 oc = c.eye - c.centre;
  const double r = 1.15 * c.radius;
  const double b = oc.dot(dir), disc = b * b - (oc.squaredNorm() - r * r);
  if (disc < 0) return -1.0;
  return std::max(0.0, -b - std::sqrt(disc));
}

void render_frame(const RayCaster& rays, const Camera& cam, int figure_items, int width, int height, int ss,
                  std::uint8_t* out, int stride) {
  const Vec3 light = (-cam.forward + 1.2 * Vec3::UnitZ() + 0.4 * cam.right).normalized();
  auto shade = [&](const Vec3& dir, double sy) -> Vec3 {
    const Vec3 sky = (1 - sy) * Vec3(0.93, 0.95, 0.98) + sy * Vec3(0.80, 0.85, 0.92);
    const double t0 = entry(cam, dir);
    if (t0 < 0) return sky;
    const RayCaster::Hit h = rays.cast(cam.eye, dir, t0, 1e30);
    if (!h.hit) return sky;
    const Vec3 p = cam.eye + h.distance * dir;
    const bool lit = !rays.occluded(p + 1e-4 * h.normal, light, 1e-4, 1e30);
    const double diffuse = std::max(0.0, h.normal.dot(light)) * (lit ? 1.0 : 0.35);
    const double facing = std::abs(h.normal.dot(dir));  // a little headlight, so that no face is flat black
    Vec3 base = h.item < figure_items ? Vec3(0.90, 0.56, 0.32) : Vec3(0.72, 0.72, 0.76);
    if (h.item < figure_items && h.item % 2) base = Vec3(0.84, 0.50, 0.28);  // neighbouring links apart
    return base * (0.22 + 0.18 * facing + 0.65 * diffuse);
  };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      Vec3 sum = Vec3::Zero();
      for (int sy = 0; sy < ss; ++sy)
        for (int sx = 0; sx < ss; ++sx) {
          const double u = (2.0 * (x + (sx + 0.5) / ss) / width - 1.0) * cam.tan_half_fov * width / height;
          const double v = (1.0 - 2.0 * (y + (sy + 0.5) / ss) / height) * cam.tan_half_fov;
          const Vec3 dir = (cam.forward + u * cam.right + v * cam.up).normalized();
          sum += shade(dir, (y + 0.5) / height);
        }
      sum /= ss * ss;
      for (int k = 0; k < 3; ++k)
        out[y * stride + 3 * x + k] = static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(sum[k], 0.0, 1.0)));
    }
}

}  // namespace

Eigen::VectorXd configuration_at(const Figure& figure, const std::vector<Eigen::VectorXd>& trajectory, double u) {
  if (trajectory.empty()) throw std::invalid_argument("configuration_at: empty trajectory");
  const std::vector<double> time = timestamps_at_velocity_limits(figure, trajectory);
  const double t = std::clamp(u, 0.0, 1.0) * time.back();
  const size_t i = std::upper_bound(time.begin(), time.end(), t) - time.begin();
  if (i == 0) return trajectory.front();
  if (i >= time.size()) return trajectory.back();
  const double span = time[i] - time[i - 1];
  const double w = span > 0 ? (t - time[i - 1]) / span : 1.0;
  return (1 - w) * trajectory[i - 1] + w * trajectory[i];
}

Image render_motion(const Problem& problem, const std::vector<Eigen::VectorXd>& trajectory, const RenderSettings& settings) {
  if (trajectory.empty()) throw std::invalid_argument("render: the trajectory has no points");
  if (settings.width < 16 || settings.height < 16 || settings.width > 8192 || settings.height > 8192)
    throw std::invalid_argument("render: frame size must be 16 to 8192 pixels a side");
  if (settings.frames < 1 || settings.frames > 64) throw std::invalid_argument("render: frames must be 1 to 64");
  if (settings.at > 1.0 || (settings.at < 0.0 && settings.at != -1.0))
    throw std::invalid_argument("render: the frame's parameter must be in [0, 1]");
  const Figure& f = *problem.figure;
  std::vector<Eigen::VectorXd> poses;
  if (settings.at >= 0) {
    poses.push_back(configuration_at(f, trajectory, settings.at));
  } else {
    for (int k = 0; k < settings.frames; ++k)
      poses.push_back(configuration_at(f, trajectory, settings.frames == 1 ? 0.0 : double(k) / (settings.frames - 1)));
  }
  const std::vector<TriangleMesh> links = link_meshes(f);
  // The camera frames the whole motion (sampled densely), the same for every frame.
  std::vector<Eigen::VectorXd> sweep;
  for (int k = 0; k <= 24; ++k) sweep.push_back(configuration_at(f, trajectory, k / 24.0));
  std::vector<TriangleMesh> obstacles;
  for (const Obstacle& o : problem.scene.environment.obstacles) obstacles.push_back(surface_mesh(o.shapes));
  const Camera cam = frame_motion(f, links, obstacles, settings.at >= 0 ? poses : sweep,
                                  double(settings.width) / settings.height);
  const int gap = poses.size() > 1 ? 4 : 0;
  Image img;
  img.width = static_cast<int>(poses.size()) * settings.width + (static_cast<int>(poses.size()) - 1) * gap;
  img.height = settings.height;
  img.rgb.assign(static_cast<size_t>(img.width) * img.height * 3, 255);
  const int stride = img.width * 3;
  auto render_pose = [&](size_t k) {
    FigureState state;
    forward_kinematics(f, poses[k], state);
    std::vector<TriangleMesh> items;
    for (size_t l = 0; l < links.size(); ++l) items.push_back(links[l].transformed(link_pose(f, state, static_cast<int>(l))));
    items.insert(items.end(), obstacles.begin(), obstacles.end());
    const RayCaster rays(items);
    render_frame(rays, cam, static_cast<int>(links.size()), settings.width, settings.height, settings.supersampling,
                 img.rgb.data() + 3 * k * (settings.width + gap), stride);
  };
  // Frames on all cores; each frame's pixels depend only on its pose, so any thread count gives the same image.
  parallel_for(poses.size(), render_pose);
  return img;
}

void write_png(const Image& image, const std::string& path) {
  std::string bytes;
  auto sink = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<size_t>(size));
  };
  if (!stbi_write_png_to_func(sink, &bytes, image.width, image.height, 3, image.rgb.data(), image.width * 3))
    throw std::runtime_error(path + ": cannot encode the PNG");
  write_file_atomically(path, bytes);
}

}  // namespace anthroplan
