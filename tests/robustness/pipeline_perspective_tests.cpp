// Perspective-correct interpolation (framework/course/perspective_interpolation.h). An attribute is
// affine on the triangle in view space, not on screen: half-way on screen between a vertex at
// w = 1 (attribute 0) and one at w = 3 (attribute 1) the attribute is 0.25, not 0.5.
#include <catch2/catch.hpp>

#include "barycentric.h"
#include "perspective_interpolation.h"
#include "pipeline_scene.h"
#include "viewport.h"

namespace {

// Where the kit's vertex stage puts a view-space point: screen (x, y, depth) and the clip w.
struct screen_vertex {
  Eigen::Vector3f screen;
  float w;
};

screen_vertex to_screen(const Eigen::Matrix4f& projection, const Eigen::Vector3f& view, int width, int height) {
  const Eigen::Vector4f clip = projection * view.homogeneous();
  return {rst::viewport(clip.head<3>() / clip.w(), width, height), clip.w()};
}

}  // namespace

TEST_CASE("perspective: half-way on screen between w = 1 and w = 3 the attribute is 0.25, not 0.5", "[perspective]") {
  // On the span from vertex 0 (w0, attribute 0) to vertex 1 (w1, attribute 1) at screen fraction s,
  // A / w is affine in s: A(s) = (s / w1) / ((1 - s) / w0 + s / w1), = s / (3 - 2 s) for w0 = 1, w1 = 3.
  for (float sign : {1.0f, -1.0f}) {  // the kit's w is negative in front of the camera
    const float w[3] = {sign * 1, sign * 3, sign * 2};
    for (float s : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
      const float got = rst::interpolate_perspective(1 - s, s, 0.0f, 0.0f, 1.0f, 0.5f, w);
      INFO("w = " << w[0] << " -> " << w[1] << ", screen fraction " << s);
      CHECK(got == Approx(s / (3 - 2 * s)).margin(1e-7));
    }
    CHECK(rst::interpolate_perspective(0.5f, 0.5f, 0.0f, 0.0f, 1.0f, 0.5f, w) == Approx(0.25f).margin(1e-7));
  }
  SECTION("vector attributes use the same weights; equal w gives the screen weights back") {
    const float w[3] = {-1, -3, -2};
    const Eigen::Vector3f got = rst::interpolate_perspective(0.5f, 0.5f, 0.0f, Eigen::Vector3f(0, 0, 0),
                                                             Eigen::Vector3f(1, 2, 4), Eigen::Vector3f(9, 9, 9), w);
    CHECK((got - Eigen::Vector3f(0.25f, 0.5f, 1)).norm() <= 1e-6f);
    const float same[3] = {-2, -2, -2};
    const auto k = rst::perspective_weights(0.2f, 0.3f, 0.5f, same);
    CHECK(k[0] == Approx(0.2f));
    CHECK(k[1] == Approx(0.3f));
    CHECK(k[2] == Approx(0.5f));
  }
}

TEST_CASE("perspective: the screen midpoint of a span from distance 1 to distance 3 is a quarter of the way",
          "[perspective][pipeline]") {
  // Through the reference projection and the viewport: P0 at distance 1, P1 at distance 3 from
  // the eye. The point of the segment that projects to the screen midpoint of their projections
  // is P0 + 0.25 (P1 - P0): the oracle intersects that pixel's ray with the segment.
  const int W = 256, H = 256;
  const Eigen::Matrix4f projection = get_projection_matrix(60, 1, 0.1f, 50);
  const Eigen::Vector3f p0(-0.3f, -0.2f, -1), p1(0.9f, 0.6f, -3);
  const screen_vertex s0 = to_screen(projection, p0, W, H), s1 = to_screen(projection, p1, W, H);
  REQUIRE(s0.w == Approx(-1));
  REQUIRE(s1.w == Approx(-3));
  const Eigen::Vector2d mid = 0.5 * (s0.screen + s1.screen).head<2>().cast<double>();
  // The segment's point at t projects to x(t) = x_ndc(t); solve x_ndc(t) = x_ndc(mid) for t.
  const double tan_half = std::tan(60 * M_PI / 360);
  const double x_ndc = 2 * mid.x() / W - 1;
  const Eigen::Vector3d a = p0.cast<double>(), b = p1.cast<double>();
  // x / (-z tan_half) = x_ndc  =>  (a.x + t (b.x - a.x)) = -x_ndc tan_half (a.z + t (b.z - a.z))
  const double t = (-x_ndc * tan_half * a.z() - a.x()) / ((b.x() - a.x()) + x_ndc * tan_half * (b.z() - a.z()));
  INFO("the segment point projecting to the screen midpoint is at t = " << t);
  CHECK(t == Approx(0.25).margin(1e-5));
  const float w[3] = {s0.w, s1.w, s1.w};
  CHECK(rst::interpolate_perspective(0.5f, 0.5f, 0.0f, 0.0f, 1.0f, 1.0f, w) == Approx(t).margin(1e-5));
}

TEST_CASE("perspective: interpolated attributes equal the ray-cast surface point at every pixel of a receding triangle",
          "[perspective][pipeline]") {
  // A triangle from distance 0.5 to 20; at each pixel centre inside, the oracle casts the pixel's
  // ray onto the triangle in view space and takes that point's barycentric coordinates in 3D.
  // The corrected weights must match within 1e-4; the plain screen-space weights are far off.
  const kit_robustness::camera cam{60, 1, 0.1, 50, 64, 64};
  const Eigen::Matrix4f projection = get_projection_matrix(60, 1, 0.1f, 50);
  const Eigen::Vector3f view[3] = {{-0.4f, -0.3f, -0.5f}, {0.35f, -0.3f, -0.5f}, {0, 8, -20}};
  Eigen::Vector3f screen[3];
  float w[3];
  for (int k = 0; k < 3; ++k) {
    const screen_vertex s = to_screen(projection, view[k], cam.width, cam.height);
    screen[k] = s.screen;
    w[k] = s.w;
  }
  const Eigen::Vector3d v0 = view[0].cast<double>(), v1 = view[1].cast<double>(), v2 = view[2].cast<double>();
  const Eigen::Vector3d normal = (v1 - v0).cross(v2 - v0);
  const double tan_half = std::tan(cam.fov * M_PI / 360);
  double worst_corrected = 0, worst_plain = 0;
  int inside = 0;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const float px = x + 0.5f, py = y + 0.5f;
      const auto [alpha, beta, gamma] = computeBarycentric2D(px, py, screen);
      if (alpha < 0 || beta < 0 || gamma < 0) continue;
      ++inside;
      const Eigen::Vector3d dir((2.0 * px / cam.width - 1) * cam.aspect * tan_half,
                                (2.0 * py / cam.height - 1) * tan_half, -1);
      const Eigen::Vector3d hit = dir * (normal.dot(v0) / normal.dot(dir));
      const double area = normal.norm();
      const double exact[3] = {(v1 - hit).cross(v2 - hit).dot(normal) / (area * area),
                               (v2 - hit).cross(v0 - hit).dot(normal) / (area * area),
                               (v0 - hit).cross(v1 - hit).dot(normal) / (area * area)};
      const auto k = rst::perspective_weights(alpha, beta, gamma, w);
      const float plain[3] = {alpha, beta, gamma};
      for (int i = 0; i < 3; ++i) {
        worst_corrected = std::max(worst_corrected, std::abs(k[i] - exact[i]));
        worst_plain = std::max(worst_plain, std::abs(plain[i] - exact[i]));
      }
    }
  INFO(inside << " pixel centres inside; largest weight error: corrected " << worst_corrected << ", uncorrected "
              << worst_plain);
  CHECK(inside > 200);
  CHECK(worst_corrected <= 1e-4);
  CHECK(worst_plain > 0.1);
}
