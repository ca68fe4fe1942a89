// Pictures of a motion (io/render.h): size, determinism, the figure in view in every frame, and moving.
#include <gtest/gtest.h>

#include "io/render.h"
#include "metrics/path_metrics.h"
#include "test_support.h"

namespace anthroplan {
namespace {

/// Pixels of the figure's colour (orange: red well above blue) in columns [x0, x0 + w).
int figure_pixels(const Image& img, int x0, int w) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = x0; x < x0 + w; ++x) {
      const std::uint8_t* p = &img.rgb[3 * (static_cast<size_t>(y) * img.width + x)];
      n += p[0] > p[2] + 60;
    }
  return n;
}

TEST(Render, AFilmstripShowsTheFigureInEveryFrameMovingAndIsDeterministic) {
  const Problem p = load_problem(test::kData + "/problems/human_clutter.yaml");
  const std::vector<Eigen::VectorXd> trajectory{p.start, p.goal};  // the straight line: enough to picture
  RenderSettings s;
  s.frames = 3;
  s.width = 96;
  s.height = 80;
  s.supersampling = 1;
  const Image a = render_motion(p, trajectory, s);
  EXPECT_EQ(a.width, 3 * 96 + 2 * 4);
  EXPECT_EQ(a.height, 80);
  ASSERT_EQ(a.rgb.size(), static_cast<size_t>(a.width) * a.height * 3);
  for (int k = 0; k < 3; ++k) EXPECT_GT(figure_pixels(a, k * 100, 96), 150) << "frame " << k;
  // The first and last frames differ (the arms rise); frames are the same camera, so only the figure moves.
  int differing = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < 96; ++x)
      differing += a.rgb[3 * (y * a.width + x)] != a.rgb[3 * (y * a.width + 200 + x)];
  EXPECT_GT(differing, 20);
  EXPECT_EQ(render_motion(p, trajectory, s).rgb, a.rgb);
  // A single frame at the start.
  s.at = 0.0;
  const Image one = render_motion(p, trajectory, s);
  EXPECT_EQ(one.width, 96);
  EXPECT_GT(figure_pixels(one, 0, 96), 150);
}

TEST(Render, ConfigurationAtInterpolatesInTimeAndSettingsOutOfRangeThrow) {
  const Problem p = load_problem(test::kData + "/problems/human_simple.yaml");
  const std::vector<Eigen::VectorXd> trajectory{p.start, p.goal};
  EXPECT_LE((configuration_at(*p.figure, trajectory, 0.0) - p.start).norm(), 1e-12);
  EXPECT_LE((configuration_at(*p.figure, trajectory, 1.0) - p.goal).norm(), 1e-12);
  EXPECT_LE((configuration_at(*p.figure, trajectory, 0.5) - 0.5 * (p.start + p.goal)).norm(), 1e-12);
  RenderSettings s;
  s.frames = 0;
  EXPECT_THROW(render_motion(p, trajectory, s), std::invalid_argument);
  s.frames = 2;
  s.width = 4;
  EXPECT_THROW(render_motion(p, trajectory, s), std::invalid_argument);
  s.width = 64;
  s.at = 1.5;
  EXPECT_THROW(render_motion(p, trajectory, s), std::invalid_argument);
  EXPECT_THROW(render_motion(p, {}, RenderSettings{}), std::invalid_argument);
}

}  // namespace
}  // namespace anthroplan
