// rst::viewport (framework/course/viewport.h): NDC [-1, 1]^2 to [0, width] x [0, height], depth = (1 - z) / 2.
#include <catch2/catch.hpp>

#include "rasterizer.h"
#include "viewport.h"

namespace {
constexpr int W = 64, H = 32;

void check_maps(const Eigen::Vector3f& ndc, const Eigen::Vector3f& expected) {
  const Eigen::Vector3f got = rst::viewport(ndc, W, H);
  INFO("viewport(" << ndc.transpose() << ") on a " << W << "x" << H << " image: expected (" << expected.transpose()
                   << "), got (" << got.transpose() << ")");
  CHECK((got - expected).norm() <= 1e-5f);
}
}  // namespace

TEST_CASE("viewport maps the NDC corners to the image corners, +y up", "[viewport]") {
  check_maps({-1, -1, 0}, {0, 0, 0.5f});  // bottom-left
  check_maps({1, -1, 0}, {W, 0, 0.5f});   // bottom-right
  check_maps({-1, 1, 0}, {0, H, 0.5f});   // top-left: y = height, not 0 (no flip here)
  check_maps({1, 1, 0}, {W, H, 0.5f});    // top-right
  check_maps({0, 0, 0}, {W / 2.0f, H / 2.0f, 0.5f});
}

TEST_CASE("viewport maps NDC z = +1 (near) to depth 0 and -1 (far) to depth 1", "[viewport]") {
  // The lecture's matrix with n = -zNear puts the near plane at NDC z = +1; smaller depth is
  // closer. The course skeleton's z * (f - n) / 2 + (f + n) / 2 inverts this order.
  check_maps({0, 0, 1}, {W / 2.0f, H / 2.0f, 0});
  check_maps({0, 0, -1}, {W / 2.0f, H / 2.0f, 1});
  CHECK(rst::viewport({0, 0, 0.9f}, W, H).z() < rst::viewport({0, 0, 0.1f}, W, H).z());
}

TEST_CASE("the NDC top-left corner lands in the first pixel of the frame buffer", "[viewport]") {
  // Image files store the top row first; frame_buffer() does too, so pixel (0, H-1) is index 0.
  rst::rasterizer r(W, H);
  const Eigen::Vector3f s = rst::viewport({-1 + 1e-3f, 1 - 1e-3f, 0}, W, H);
  CHECK(r.get_index(int(s.x()), int(s.y())) == 0);
  const Eigen::Vector3f t = rst::viewport({1 - 1e-3f, -1 + 1e-3f, 0}, W, H);
  CHECK(r.get_index(int(t.x()), int(t.y())) == W * H - 1);
}
