// Vertices behind the camera and triangles crossing the near plane (framework/course/clip.h clips against
// the near plane only; docs/students/conventions.md). The correct answer: only the part of the triangle
// with z_view <= -zNear is drawn, as one convex polygon; no vertex with w >= -zNear (at or behind
// the camera plane, or between it and the near plane) reaches the divide and the viewport.
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>

#include "clip.h"
#include "pipeline_scene.h"

using kit_robustness::camera;

namespace {

const Eigen::Vector3f white(255, 255, 255);

rst::clip_vertex make_vertex(const Eigen::Matrix4f& projection, const Eigen::Vector3d& view) {
  rst::clip_vertex v;
  v.view_pos = view.cast<float>();
  v.position = projection * v.view_pos.homogeneous();
  return v;
}

// Drops consecutive vertices closer than tol (a vertex on the plane may come out once or twice).
std::vector<Eigen::Vector3d> merge_close(std::vector<Eigen::Vector3d> p, double tol) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& v : p)
    if (out.empty() || (v - out.back()).norm() > tol) out.push_back(v);
  while (out.size() > 1 && (out.front() - out.back()).norm() <= tol) out.pop_back();
  return out;
}

// Largest distance between matching vertices of two polygons given in the same cyclic order
// (infinity if the vertex counts differ).
double polygon_distance(const std::vector<Eigen::Vector3d>& got, const std::vector<Eigen::Vector3d>& expected) {
  if (got.size() != expected.size()) return std::numeric_limits<double>::infinity();
  if (got.empty()) return 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t shift = 0; shift < got.size(); ++shift) {
    double worst = 0;
    for (size_t i = 0; i < got.size(); ++i)
      worst = std::max(worst, (got[(i + shift) % got.size()] - expected[i]).norm());
    best = std::min(best, worst);
  }
  return best;
}

}  // namespace

TEST_CASE("near-plane clipping gives the visible convex polygon, vertex by vertex, for 4000 random triangles",
          "[clip][near]") {
  // The oracle clips the same triangle in view space, in double, against z = -zNear. Clipping a
  // convex polygon by a half-space keeps it convex, so matching its vertices in order proves
  // convexity too. Vertices are kept 1e-3 zNear away from the plane so that float and double
  // agree on which side each one is; the exact cases are the next test.
  std::mt19937 rng(4);
  int crossing = 0, compared = 0;
  double worst_error = 0, worst_w = -std::numeric_limits<double>::infinity();
  for (double z_near : {1e-3, 0.1, 1.0, 10.0}) {
    const Eigen::Matrix4f projection = get_projection_matrix(60, 1.5f, float(z_near), float(1000 * z_near));
    std::uniform_real_distribution<double> xy(-10 * z_near, 10 * z_near), z(-20 * z_near, 5 * z_near);
    for (int n = 0; n < 1000; ++n) {
      std::vector<Eigen::Vector3d> view;
      while (view.size() < 3) {
        const Eigen::Vector3d p(xy(rng), xy(rng), z(rng));
        if (std::abs(p.z() + z_near) > 1e-3 * z_near) view.push_back(p.cast<float>().cast<double>());
      }
      std::vector<rst::clip_vertex> triangle;
      for (const auto& p : view) triangle.push_back(make_vertex(projection, p));
      const std::vector<rst::clip_vertex> out = rst::clip_polygon(triangle);
      const std::vector<Eigen::Vector3d> expected = kit_robustness::clip_near_view(view, z_near);
      std::vector<Eigen::Vector3d> got;
      for (const auto& v : out) {
        got.push_back(v.view_pos.cast<double>());
        worst_w = std::max(worst_w, v.position.w() / z_near);
      }
      const auto in_front =
          std::count_if(view.begin(), view.end(), [&](const Eigen::Vector3d& p) { return p.z() < -z_near; });
      crossing += in_front == 1 || in_front == 2;
      const double error = polygon_distance(got, expected) / z_near;
      worst_error = std::max(worst_error, error);
      ++compared;
      if (error > 1e-4) {
        INFO("zNear " << z_near << ", triangle " << n << ": expected " << expected.size() << " vertices, got "
                      << got.size() << "; largest vertex error " << error << " zNear");
        CHECK(error <= 1e-4);
      }
    }
  }
  INFO(compared << " triangles, " << crossing << " crossing the near plane; largest vertex error " << worst_error
                << " zNear; largest w / zNear " << worst_w);
  CHECK(crossing > 1000);
  CHECK(worst_error <= 1e-4);
  // Nothing at or behind the camera plane (w >= 0), nor between it and the near plane, survives:
  // w = z_view <= -zNear for every output vertex, up to float rounding.
  CHECK(worst_w <= -1 + 1e-5);
}

TEST_CASE("vertices exactly on the near plane or the camera plane", "[clip][near]") {
  const double z_near = 0.1;
  const Eigen::Matrix4f projection = get_projection_matrix(45, 1, float(z_near), 50);
  auto clip = [&](std::vector<Eigen::Vector3d> view) {
    std::vector<rst::clip_vertex> t;
    for (auto& p : view) t.push_back(make_vertex(projection, p));
    return rst::clip_polygon(t);
  };
  auto view_polygon = [](const std::vector<rst::clip_vertex>& p) {
    std::vector<Eigen::Vector3d> out;
    for (const auto& v : p) out.push_back(v.view_pos.cast<double>());
    return merge_close(out, 1e-6);
  };
  auto check_w = [&](const std::vector<rst::clip_vertex>& p) {
    for (const auto& v : p) {
      INFO("output vertex at w = " << v.position.w() << "; zNear = " << z_near);
      CHECK(v.position.w() <= -z_near * (1 - 1e-5));
    }
  };
  const Eigen::Vector3d a(-1, -1, -4), b(1, -1, -4);

  SECTION("a vertex at the eye (w = 0): the triangle's plane contains the eye, so it is seen edge-on") {
    // The visible part is A, B and the two near-plane points on the edges to the eye; those lie
    // on the rays from the eye through A and B, so on screen the polygon has zero area.
    const auto out = clip({a, b, {0, 0, 0}});
    check_w(out);
    CHECK(view_polygon(out).size() == 4);
  }
  SECTION("a vertex on the camera plane off the axis (w = 0): a quadrilateral") {
    const auto out = clip({a, b, {0, 2, 0}});
    check_w(out);
    const auto expected = kit_robustness::clip_near_view({a, b, {0, 2, 0}}, z_near);
    CHECK(polygon_distance(view_polygon(out), expected) <= 1e-6);
  }
  SECTION("one vertex on the near plane, the others in front: the triangle unchanged") {
    const Eigen::Vector3d on(0, 1, -z_near);
    CHECK(polygon_distance(view_polygon(clip({a, b, on})), {a, b, on.cast<float>().cast<double>()}) <= 1e-6);
  }
  SECTION("one vertex on the near plane, the others behind the camera: at most that one point") {
    const auto out = clip({{-1, -1, 4}, {1, -1, 4}, {0, 1, -z_near}});
    check_w(out);
    CHECK(view_polygon(out).size() <= 1);
  }
  SECTION("an edge in the near plane, the third vertex behind the camera: at most that edge") {
    const auto out = clip({{-1, -1, -z_near}, {1, -1, -z_near}, {0, 1, 3}});
    check_w(out);
    CHECK(view_polygon(out).size() <= 2);
  }
}

namespace {

// Draws the triangles of the planar convex polygon `view` (a fan from vertex 0) and checks the
// picture: coverage as the polygon clipped at z = -zNear and projected; at every lit pixel the
// depth of the polygon's plane along that pixel's ray, zFar (d - zNear) / (d (zFar - zNear)); and
// never a depth below 0, which only a point nearer than the near plane can get.
void check_clipped_render(const camera& cam, const std::vector<Eigen::Vector3d>& view, size_t triangles_rasterized) {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3i> fan;
  for (const auto& p : view) positions.push_back(p.cast<float>());
  for (int i = 1; i + 1 < int(view.size()); ++i) fan.emplace_back(0, i, i + 1);
  rst::rasterizer r(cam.width, cam.height);
  kit_robustness::draw_view_space(r, cam, positions, fan, std::vector<Eigen::Vector3f>(view.size(), white));

  const auto visible = kit_robustness::project_polygon(kit_robustness::clip_near_view(view, cam.z_near), cam);
  const auto coverage = kit_robustness::compare_coverage(r, visible, 1e-2);
  INFO("expected (top row first):\n" << coverage.expected_ascii << "got:\n" << kit_test::ascii(r));
  CHECK(coverage.checked > cam.width * cam.height * 3 / 4);
  CHECK(coverage.wrong == 0);
  CHECK(r.counters().triangles_clipped_away == 0);
  CHECK(r.counters().triangles_rasterized == triangles_rasterized);

  const Eigen::Vector3d normal = (view[1] - view[0]).cross(view[2] - view[0]);
  const double tan_half = std::tan(cam.fov * M_PI / 360);
  double worst = 0, lowest = 1;
  int lit = 0;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const float stored = r.depth_buffer()[r.get_index(x, y)];
      if (stored == std::numeric_limits<float>::infinity()) continue;
      ++lit;
      lowest = std::min(lowest, double(stored));
      // The ray through the pixel centre, (x_ndc aspect tan, y_ndc tan, -1) t, meets the plane at
      // distance d = t.
      const Eigen::Vector3d dir((2 * (x + 0.5) / cam.width - 1) * cam.aspect * tan_half,
                                (2 * (y + 0.5) / cam.height - 1) * tan_half, -1);
      const double d = normal.dot(view[0]) / normal.dot(dir);
      worst = std::max(worst, std::abs(stored - kit_robustness::exact_depth(d, cam.z_near, cam.z_far)));
    }
  INFO(lit << " lit pixels; largest depth error " << worst << ", smallest depth " << lowest);
  CHECK(lit > cam.width * cam.height / 8);
  CHECK(worst <= 1e-5);
  CHECK(lowest >= 0);
}

}  // namespace

TEST_CASE("a floor reaching behind the camera renders as its visible part with the right depth",
          "[clip][near][pipeline]") {
  // A quad on the plane y = -1 from z = +5 (behind the camera) to z = -20, split into a triangle
  // with two vertices behind the camera (visible part: a triangle) and one with one vertex behind
  // (a quadrilateral, drawn as 2 triangles): 3 triangles rasterized.
  check_clipped_render({60, 1, 0.1, 50, 64, 64}, {{-10, -1, 5}, {10, -1, 5}, {10, -1, -20}, {-10, -1, -20}}, 3);
}

TEST_CASE("a triangle whose near-plane cut crosses the middle of the image", "[clip][near][pipeline]") {
  // A and B 2 units in front, C 1 unit behind the camera, placed so that the triangle meets the
  // near plane (z = -0.1) on the line y = 0, x from -0.18 to 0.18: the cut runs across the whole
  // image through its centre, and the part of the triangle between the near plane and the camera
  // would be drawn just above it, with depths below 0, by a clipper that clipped at the camera
  // plane instead.
  const double yc = -0.5 + 3 / 1.9 * 0.5;  // y(z) = -0.5 + (z + 2) (yc + 0.5) / 3 is 0 at z = -0.1
  check_clipped_render({60, 1, 0.1, 50, 64, 64}, {{-0.5, -0.5, -2}, {0.5, -0.5, -2}, {0, yc, 1}}, 2);
}

TEST_CASE("triangles touching the camera plane render without error, as their visible part", "[clip][near][pipeline]") {
  // Without clipping, a vertex with w = 0 divides by zero and the Triangle setter rejects the
  // infinite position; clipped, it never reaches the divide.
  const camera cam{60, 1, 0.1, 50, 64, 64};
  const Eigen::Vector3d a(-1, -1, -4), b(1, -1, -4);
  SECTION("a vertex at the eye: the triangle is seen edge-on and covers no pixel") {
    rst::rasterizer r(cam.width, cam.height);
    REQUIRE_NOTHROW(kit_robustness::draw_view_space(r, cam, {a.cast<float>(), b.cast<float>(), {0, 0, 0}}, {{0, 1, 2}},
                                                    {white, white, white}));
    INFO(kit_test::ascii(r));
    for (const auto& c : r.frame_buffer()) REQUIRE(c.isZero());
  }
  SECTION("a vertex on the camera plane above the axis: the part above the line A-B, up off the image") {
    const Eigen::Vector3d c(0, 2, 0);
    rst::rasterizer r(cam.width, cam.height);
    REQUIRE_NOTHROW(kit_robustness::draw_view_space(r, cam, {a.cast<float>(), b.cast<float>(), c.cast<float>()},
                                                    {{0, 1, 2}}, {white, white, white}));
    const auto visible = kit_robustness::project_polygon(kit_robustness::clip_near_view({a, b, c}, cam.z_near), cam);
    const auto coverage = kit_robustness::compare_coverage(r, visible, 1e-2);
    INFO("expected (top row first):\n" << coverage.expected_ascii << "got:\n" << kit_test::ascii(r));
    CHECK(coverage.checked > cam.width * cam.height * 3 / 4);
    CHECK(coverage.wrong == 0);
    CHECK(!kit_test::pixel(r, cam.width / 2, cam.height - 1).isZero());
    CHECK(kit_test::pixel(r, cam.width / 2, 0).isZero());
  }
}
