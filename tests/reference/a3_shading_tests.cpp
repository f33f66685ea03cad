// The A3 reference (reference/a3): perspective-correct interpolation, Blinn-Phong at a point
// computed by hand, the bump normal's direction, bilinear filtering.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/core.hpp>

#include "a3.h"
#include "rasterizer.h"

namespace {

// A 16 x 16 image with one triangle whose w differ, so screen and surface weights differ.
Triangle grazing_triangle() {
  Triangle t;
  t.setVertex(0, {0, 0, 0.5f});
  t.setVertex(1, {16, 0, 0.5f});
  t.setVertex(2, {0, 16, 0.5f});
  t.setW(0, -1);
  t.setW(1, -4);
  t.setW(2, -1);
  t.setTexCoord(0, 0, 0);
  t.setTexCoord(1, 1, 0);
  t.setTexCoord(2, 0, 0);
  t.setNormal(0, {0, 0, 1});
  t.setNormal(1, {0, 0, 1});
  t.setNormal(2, {0, 0, 1});
  return t;
}

// A texture whose columns rise in height from left to right (grey 0, 64, 128, 192).
Texture ramp_in_u() {
  cv::Mat image(4, 4, CV_8UC1);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) image.at<uchar>(r, c) = uchar(64 * c);
  return Texture(image);
}

}  // namespace

TEST_CASE("A3T1 reference interpolates texture coordinates perspective-correctly") {
  rst::rasterizer r(16, 16);
  r.set_fragment_shader([](const fragment_shader_payload& p) { return Eigen::Vector3f(p.tex_coords.x(), 0, 0); });
  r.draw_shaded_screen_triangles({grazing_triangle()});
  // Pixel (7, 0), centre (7.5, 0.5): screen weights beta = 7.5 / 16, alpha = 1 - 8 / 16, gamma = 0.5 / 16.
  const float alpha = 0.5f, beta = 7.5f / 16, gamma = 0.5f / 16;
  const float perspective = (beta / 4) / (alpha / 1 + beta / 4 + gamma / 1);
  const float u = r.frame_buffer()[r.get_index(7, 0)].x();
  CHECK(u == Approx(perspective).epsilon(1e-4));
  CHECK(std::abs(u - beta) > 0.25f);  // the affine answer is far off
}

TEST_CASE("A3T2 reference: one light straight along the normal, the other behind the surface") {
  // At p = (20, 20, 10) with n = +z: light 1 (20, 20, 20) is 10 away along n (I / r^2 = 5,
  // n.l = 1); light 2 (-20, 20, 0) is below the surface's plane; both half vectors give
  // n.h < 0.6, whose 150th power is below 1e-30. L = ka Ia + kd * 5 = 0.05 + 0.5.
  fragment_shader_payload p({0.1f, 0.1f, 0.1f}, {0, 0, 1}, {0, 0}, nullptr);
  p.view_pos = {20, 20, 10};
  const Eigen::Vector3f c = phong_fragment_shader(p);
  CHECK(c.x() == Approx(0.55f * 255).epsilon(1e-4));
  CHECK(c.y() == Approx(c.x()));
  // An unnormalised normal gives the same colour.
  p.normal = {0, 0, 7};
  CHECK(phong_fragment_shader(p).x() == Approx(0.55f * 255).epsilon(1e-4));
}

TEST_CASE("A3T4 reference: a height rising along +u tilts the normal towards -u") {
  const Texture map = ramp_in_u();
  fragment_shader_payload p({0.5f, 0.5f, 0.5f}, {0, 0, 1}, {0.3f, 0.5f}, &map);
  const Eigen::Vector3f n = bump_normal(p);
  // At the front, T = +x and B = +y; dU = kh kn (h(u + 1/4) - h(u)) = 0.02 * sqrt(3) * 64, dV = 0.
  const float dU = 0.02f * std::sqrt(3.0f) * 64;
  CHECK(n.norm() == Approx(1));
  CHECK(n.x() == Approx(-dU / std::sqrt(1 + dU * dU)).epsilon(1e-4));
  CHECK(n.y() == Approx(0).margin(1e-6));
  // A flat map leaves the normal alone.
  const Texture flat(cv::Mat(4, 4, CV_8UC1, cv::Scalar(100)));
  p.texture = &flat;
  CHECK((bump_normal(p) - Eigen::Vector3f(0, 0, 1)).norm() < 1e-6f);
}

TEST_CASE("A3T6 reference: bilinear at texel centres, between them, and outside [0, 1]") {
  cv::Mat image(2, 2, CV_8UC1);
  image.at<uchar>(0, 0) = 0;
  image.at<uchar>(0, 1) = 100;
  image.at<uchar>(1, 0) = 200;
  image.at<uchar>(1, 1) = 40;
  const Texture t(image);
  CHECK(t.getColorBilinear(0.25f, 0.75f).x() == Approx(0));     // top-left centre
  CHECK(t.getColorBilinear(0.75f, 0.25f).x() == Approx(40));    // bottom-right centre
  CHECK(t.getColorBilinear(0.5f, 0.75f).x() == Approx(50));     // between the top two
  CHECK(t.getColorBilinear(0.5f, 0.5f).x() == Approx(85));      // the mean of all four
  CHECK(t.getColorBilinear(-3, 0.25f).x() == Approx(200));      // clamped to the left edge
  CHECK(t.getColorBilinear(0.0f, 1.0f).x() == Approx(0));       // the corner texel
}
