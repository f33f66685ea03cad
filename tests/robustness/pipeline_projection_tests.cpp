// Extreme projections and rotations with the reference A1 tasks: fields of view of 1 and 179
// degrees, aspect ratios 1:100 and 100:1, rotations by angles far beyond 360 degrees, rotation
// axes of any length (never the zero axis).
#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

#include "pipeline_scene.h"
#include "viewport.h"

namespace {

double max_difference(const Eigen::Matrix4f& a, const Eigen::Matrix4f& b) {
  return (a - b).cast<double>().cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("projection: fov 1 and 179 degrees and aspect 1:100 and 100:1 put every point where the pinhole puts it",
          "[projection]") {
  // The pinhole oracle: NDC x = x cot(fov / 2) / (aspect d), NDC y = y cot(fov / 2) / d at
  // distance d = -z_view; depth zFar (d - zNear) / (d (zFar - zNear)). Points on the frustum's
  // edges land on NDC +-1. Tolerance: 1e-5 relative on x and y (float matrix entries), 1e-5 on
  // depth.
  double worst_xy = 0, worst_depth = 0;
  for (float fov : {1.0f, 45.0f, 179.0f})
    for (float aspect : {0.01f, 1.0f, 100.0f})
      for (const auto& [z_near, z_far] : {std::pair<float, float>{0.1f, 50}, {1e-3f, 1e5f}}) {
        const Eigen::Matrix4f p = get_projection_matrix(fov, aspect, z_near, z_far);
        REQUIRE(p.allFinite());
        const double cot = 1 / std::tan(double(fov) * M_PI / 360);
        for (double d : {double(z_near), 2.0 * z_near, 0.5 * z_far, double(z_far)})
          for (double u : {-1.0, -0.3, 0.0, 0.7, 1.0})
            for (double v : {-1.0, 0.5, 1.0}) {
              // The view-space point that should land on NDC (u, v).
              const Eigen::Vector3d view(u * aspect * d / cot, v * d / cot, -d);
              const Eigen::Vector4f clip = p * view.cast<float>().homogeneous();
              const Eigen::Vector3f ndc = clip.head<3>() / clip.w();
              const double depth = rst::viewport(ndc, 1, 1).z();
              const double exy = std::max(std::abs(ndc.x() - u), std::abs(ndc.y() - v));
              const double ez = std::abs(depth - kit_robustness::exact_depth(d, z_near, z_far));
              worst_xy = std::max(worst_xy, exy);
              worst_depth = std::max(worst_depth, ez);
              if (exy > 1e-5 || ez > 1e-5) {
                INFO("fov " << fov << ", aspect " << aspect << ", zNear " << z_near << ", zFar " << z_far << ": ("
                            << view.transpose() << ") expected NDC (" << u << ", " << v << "), got (" << ndc.x() << ", "
                            << ndc.y() << "); depth error " << ez);
                CHECK(exy <= 1e-5);
                CHECK(ez <= 1e-5);
              }
            }
      }
  INFO("largest NDC error " << worst_xy << ", largest depth error " << worst_depth);
  CHECK(worst_xy <= 1e-5);
  CHECK(worst_depth <= 1e-5);
}

TEST_CASE(
    "projection: a triangle rendered with fov 1 or 179 degrees and aspect 100:1 or 1:100 covers the expected pixels",
    "[projection][pipeline]") {
  const Eigen::Vector3f white(255, 255, 255);
  struct view_case {
    double fov, aspect;
    int width, height;
  };
  for (const view_case& c : {view_case{1, 1, 48, 48}, view_case{179, 1, 48, 48}, view_case{45, 100, 400, 4},
                             view_case{45, 0.01, 4, 400}, view_case{179, 100, 400, 4}}) {
    const kit_robustness::camera cam{c.fov, c.aspect, 0.1, 50, c.width, c.height};
    // A triangle spanning most of the view at distance 10, placed by the oracle itself: its
    // vertices are the view-space points that should project to NDC (-0.8, -0.7), (0.9, -0.2),
    // (0.1, 0.8), at different distances.
    const double tan_half = std::tan(c.fov * M_PI / 360);
    auto at = [&](double u, double v, double d) -> Eigen::Vector3d {
      return Eigen::Vector3d(u * c.aspect * tan_half * d, v * tan_half * d, -d).cast<float>().cast<double>();
    };
    const std::vector<Eigen::Vector3d> view{at(-0.8, -0.7, 10), at(0.9, -0.2, 5), at(0.1, 0.8, 20)};
    rst::rasterizer r(c.width, c.height);
    kit_robustness::draw_view_space(r, cam, {view[0].cast<float>(), view[1].cast<float>(), view[2].cast<float>()},
                                    {{0, 1, 2}}, {white, white, white});
    const auto coverage = kit_robustness::compare_coverage(r, kit_robustness::project_polygon(view, cam), 1e-2);
    INFO("fov " << c.fov << ", aspect " << c.aspect << "\nexpected:\n"
                << coverage.expected_ascii << "got:\n"
                << kit_test::ascii(r));
    CHECK(coverage.checked > c.width * c.height / 2);
    CHECK(coverage.wrong == 0);
  }
}

TEST_CASE("rotation: angles far beyond 360 degrees give the rotation by the reduced angle", "[rotation]") {
  // The reduced angle is fmod(angle, 360), exact in double. The float angle itself is exact for
  // these values (integers below 2^24, or halves). Tolerance on every matrix entry: 1e-6 (the
  // float rounding of the entries is 6e-8; the rest is the double-precision angle in radians,
  // whose error grows with the angle).
  const Eigen::Vector3f axis(1, -2, 0.5f);
  double worst = 0;
  for (float angle : {1e4f, -1e4f, 36045.0f, 123456.5f, 1e6f, 1e7f, -1e7f, 16777215.0f}) {
    const float reduced = float(std::fmod(double(angle), 360.0));
    const double e_rot = max_difference(get_rotation(axis, angle), get_rotation(axis, reduced));
    const double e_model = max_difference(get_model_matrix(angle), get_model_matrix(reduced));
    INFO("angle " << angle << " (reduced " << reduced << "): get_rotation differs by " << e_rot
                  << ", get_model_matrix by " << e_model);
    CHECK(e_rot <= 1e-6);
    CHECK(e_model <= 1e-6);
    worst = std::max({worst, e_rot, e_model});
  }
  INFO("largest entry difference " << worst);
  CHECK(worst <= 1e-6);
  SECTION("1e4 degrees is 27 turns plus 280 degrees") {
    CHECK(max_difference(get_model_matrix(1e4f), get_model_matrix(280)) <= 1e-6);
    CHECK(max_difference(get_model_matrix(1e4f), get_model_matrix(-80)) <= 1e-6);
  }
}

TEST_CASE("rotation: an axis of any length gives the rotation about its direction", "[rotation]") {
  // Rodrigues' formula needs the unit axis. Scales from 1e-35 (whose squared length underflows in
  // float but not in the reference's double) to 1e30. (A float denormal axis has lost mantissa
  // bits: its direction is no longer the same.)
  const Eigen::Vector3f direction = Eigen::Vector3f(2, -1, 3).normalized();
  const Eigen::Matrix4f unit = get_rotation(direction, 73);
  for (float scale : {1e-35f, 1e-20f, 1e-3f, 0.5f, 7.0f, 1e3f, 1e20f, 1e30f}) {
    const Eigen::Matrix4f m = get_rotation(direction * scale, 73);
    INFO("axis scaled by " << scale << ":\n" << m);
    REQUIRE(m.allFinite());
    CHECK(max_difference(m, unit) <= 1e-6);
  }
  INFO("a negative axis rotates the other way");
  CHECK(max_difference(get_rotation(-direction, 73), get_rotation(direction, -73)) <= 1e-6);
}

TEST_CASE("rotation: a zero or non-finite axis throws std::invalid_argument saying why, never returns NaN",
          "[rotation]") {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Eigen::Vector3f> zero_axes{{0, 0, 0}, {-0.0f, 0, -0.0f}}, non_finite_axes{{inf, 0, 0}, {0, nan, 1}};
  for (const Eigen::Vector3f& axis : zero_axes) {
    INFO("axis (" << axis.transpose() << ")");
    CHECK_THROWS_AS(get_rotation(axis, 30), std::invalid_argument);
    CHECK_THROWS_WITH(get_rotation(axis, 30), Catch::Contains("zero") && Catch::Contains("direction"));
    CHECK_THROWS_AS(get_rotation(axis, 0), std::invalid_argument);  // even a rotation by 0 needs an axis
  }
  for (const Eigen::Vector3f& axis : non_finite_axes) {
    INFO("axis (" << axis.transpose() << ")");
    CHECK_THROWS_AS(get_rotation(axis, 30), std::invalid_argument);
  }
}
