// A1T2: get_projection_matrix(eye_fov, aspect_ratio, zNear, zFar), the lecture's
// M_ortho * M_persp->ortho with n = -zNear and f = -zFar (docs/conventions.md).
// Tolerances: matrix entries relative 1e-4 (matrix_check.h); NDC coordinates 1e-4; pixels 0.5.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <vector>

#include "a1.h"
#include "camera.h"
#include "matrix_check.h"
#include "rasterizer.h"
#include "viewport.h"

using namespace a1_test;

namespace {

struct projection_call {
  float fov, aspect, zNear, zFar;
  Eigen::Matrix4f expected;  // the lecture's matrix for this call, entries to 9 digits
};

projection_call course_call() {
  projection_call c{45, 1, 0.1f, 50, {}};
  // clang-format off
  c.expected << -2.41421356f, 0, 0, 0,
                0, -2.41421356f, 0, 0,
                0, 0, -1.00400802f, -0.200400802f,
                0, 0, 1, 0;
  // clang-format on
  return c;
}

projection_call wide_call() {
  projection_call c{60, 16.0f / 9.0f, 1, 100, {}};
  // clang-format off
  c.expected << -0.974278579f, 0, 0, 0,
                0, -1.73205081f, 0, 0,
                0, 0, -1.02020202f, -2.02020202f,
                0, 0, 1, 0;
  // clang-format on
  return c;
}

std::string call_name(const projection_call& c) {
  std::ostringstream out;
  out << "get_projection_matrix(" << c.fov << ", " << c.aspect << ", " << c.zNear << ", " << c.zFar << ")";
  return out.str();
}

bool close_ratio(double ratio, double wanted) { return std::abs(ratio - wanted) <= 1e-3 * std::abs(wanted); }

// Names the classic A1T2 mistakes by how the matrix behaves, compared with the expected one.
std::string diagnose_projection(const Eigen::Matrix4f& m, const projection_call& c) {
  std::ostringstream out;
  const Eigen::Matrix4f& e = c.expected;
  if (!m.allFinite()) {
    out << "  Your matrix has NaN or infinite entries: a division by zero?\n"
           "  (1 / 2 is 0 in C++: write 0.5f.)\n";
    return out.str();
  }
  if (matrices_close(m, Eigen::Matrix4f::Identity())) {
    out << "  Your matrix is the identity: is this still the stub? With w = 1\n"
           "  every point counts as behind the camera, so nothing is drawn.\n";
    return out.str();
  }
  const Eigen::RowVector4f last_row = m.row(3);
  if (std::abs(last_row(2) + 1) < 1e-4f && last_row.cwiseAbs().sum() < 1 + 1e-3f)
    out << "  Mistake: OpenGL's matrix. Your last row is (0 0 -1 0), so w = -z.\n"
           "  This course uses the lecture's matrix with n = -zNear, f = -zFar,\n"
           "  whose last row (0 0 1 0) makes w = z (negative in front).\n";
  else if ((last_row - Eigen::RowVector4f(0, 0, 1, 0)).cwiseAbs().maxCoeff() > 1e-4f)
    out << "  Your last row is " << show_vector(last_row.transpose()) << "; it must be\n"
        << "  (0 0 1 0), so that w = z (the last row of M_persp->ortho).\n";

  // x and y scales: the diagonal entries (0,0) and (1,1).
  const double rx = m(0, 0) / e(0, 0), ry = m(1, 1) / e(1, 1);
  const double half = c.fov * M_PI / 360.0;
  if (close_ratio(rx, -1) && close_ratio(ry, -1))
    out << "  Mistake: positive n and f. Your x and y have the wrong sign (the image\n"
           "  turns by 180 degrees) and z lands beyond the far plane (NDC z < -1).\n"
           "  The planes are at n = -zNear = "
        << -c.zNear << "\n  and f = -zFar = " << -c.zFar << ": the camera looks down -z.\n";
  else if (close_ratio(std::abs(rx), std::tan(half) / std::tan(2 * half)) &&
           close_ratio(std::abs(ry), std::tan(half) / std::tan(2 * half)))
    out << "  Mistake: the fov used as the half angle. t = tan(eye_fov / 2) * |n|:\n"
           "  eye_fov is the FULL vertical angle.\n";
  else if (close_ratio(std::abs(rx), std::tan(half) / std::tan(c.fov / 2.0)) &&
           close_ratio(std::abs(ry), std::tan(half) / std::tan(c.fov / 2.0)))
    out << "  Mistake: degrees passed to std::tan. Convert eye_fov / 2 to radians.\n";
  else if (c.aspect != 1 && close_ratio(m(0, 0) / e(1, 1), 1) && close_ratio(m(1, 1) / e(0, 0), 1))
    out << "  Mistake: the aspect ratio applied to y. The half width is\n"
           "  r = aspect_ratio * t; the half height t comes from the fov alone.\n";
  else if (c.aspect != 1 && close_ratio(std::abs(rx), c.aspect * c.aspect) && close_ratio(std::abs(ry), 1))
    out << "  Mistake: r = t / aspect_ratio. The half width is r = aspect_ratio * t.\n";

  // z: the near plane must land on NDC z = +1 and the far plane on -1.
  const float near_z = apply_and_divide(m, {0, 0, -c.zNear}).z(), far_z = apply_and_divide(m, {0, 0, -c.zFar}).z();
  if (std::abs((near_z - far_z) - 2) < 1e-3f && std::abs(near_z - 1) > 1e-3f)
    out << "  Mistake: missing translation in M_ortho. Your near plane goes to\n"
        << "  z = " << near_z << " and the far plane to z = " << far_z << ": the range has the\n"
        << "  right length but is not centred. Translate by -(n + f) / 2 first.\n";
  return out.str();
}

void check_matrix(const projection_call& c) {
  const Eigen::Matrix4f yours = get_projection_matrix(c.fov, c.aspect, c.zNear, c.zFar);
  INFO(call_name(c) << "\n" << compare(yours, c.expected) << diagnose_projection(yours, c));
  CHECK(matrices_close(yours, c.expected));
}

// One row of a "point -> NDC" table: where the view-space point p lands, and whether that is
// `wanted` (1e-4 per coordinate). Adds 1 to *wrong when it is not.
std::string ndc_row(const Eigen::Matrix4f& m, const Eigen::Vector3f& p, const Eigen::Vector3f& wanted, int* wrong) {
  const Eigen::Vector4f clip = apply(m, p);
  const Eigen::Vector3f ndc = clip.head<3>() / clip.w();
  const bool right = (ndc - wanted).cwiseAbs().maxCoeff() <= 1e-4f;  // false for NaN too
  *wrong += !right;
  std::ostringstream out;
  out << "    " << show_vector(p) << (right ? "" : "  <- wrong") << "\n      expected " << show_vector(wanted)
      << ", yours " << show_vector(ndc) << "\n";
  return out.str();
}

}  // namespace

TEST_CASE("A1T2 matrix for the course's call (fov 45 aspect 1 near 0.1 far 50)", "[A1T2]") {
  check_matrix(course_call());
}

TEST_CASE("A1T2 matrix for a wide call (fov 60 aspect 16/9 near 1 far 100)", "[A1T2]") { check_matrix(wide_call()); }

TEST_CASE("A1T2 maps the corners of the near and far planes to the corners of the NDC cube", "[A1T2]") {
  for (const projection_call& c : {course_call(), wide_call()}) {
    const Eigen::Matrix4f m = get_projection_matrix(c.fov, c.aspect, c.zNear, c.zFar);
    // The frustum: at distance d in front of the camera, the half height is tan(fov / 2) * d and the
    // half width aspect times that. The near plane goes to NDC z = +1, the far plane to -1.
    const double tan_half = std::tan(c.fov * M_PI / 360.0);
    std::string table;
    int wrong = 0;
    for (float d : {c.zNear, c.zFar}) {
      const float t = float(tan_half * d), r = c.aspect * t;
      const float z_ndc = d == c.zNear ? 1.0f : -1.0f;
      table += d == c.zNear ? "  near plane:\n" : "  far plane:\n";
      table += ndc_row(m, {r, t, -d}, {1, 1, z_ndc}, &wrong);
      table += ndc_row(m, {-r, t, -d}, {-1, 1, z_ndc}, &wrong);
      table += ndc_row(m, {-r, -t, -d}, {-1, -1, z_ndc}, &wrong);
      table += ndc_row(m, {r, -t, -d}, {1, -1, z_ndc}, &wrong);
    }
    INFO(call_name(c) << "\nThe corners of the frustum (view space) and where they must land in NDC:\n"
                      << table << diagnose_projection(m, c));
    CHECK(wrong == 0);
  }
}

TEST_CASE("A1T2 keeps right on the right and up up with w < 0 in front of the camera", "[A1T2]") {
  for (const projection_call& c : {course_call(), wide_call()}) {
    const Eigen::Matrix4f m = get_projection_matrix(c.fov, c.aspect, c.zNear, c.zFar);
    struct probe {
      Eigen::Vector3f p;
      int x_sign, y_sign;
      const char* name;
    };
    const probe probes[] = {{{1, 0, -5}, +1, 0, "right"},
                            {{-1, 0, -5}, -1, 0, "left"},
                            {{0, 1, -5}, 0, +1, "above"},
                            {{0, -1, -5}, 0, -1, "below"}};
    std::ostringstream table;
    int wrong = 0;
    for (const probe& pr : probes) {
      const Eigen::Vector4f clip = apply(m, pr.p);
      const Eigen::Vector3f ndc = clip.head<3>() / clip.w();
      const bool w_right = std::abs(clip.w() + 5) <= 5e-4f;
      const bool x_right = pr.x_sign == 0 ? std::abs(ndc.x()) < 1e-4f : ndc.x() * pr.x_sign > 0;
      const bool y_right = pr.y_sign == 0 ? std::abs(ndc.y()) < 1e-4f : ndc.y() * pr.y_sign > 0;
      wrong += !(w_right && x_right && y_right);
      table << "    " << show_vector(pr.p) << " (" << pr.name << "): w = " << clip.w() << ", NDC x = " << ndc.x()
            << ", y = " << ndc.y() << (w_right && x_right && y_right ? "" : "  <- wrong") << "\n";
    }
    INFO(call_name(c) << "\nPoints 5 in front of the camera, right / left / above / below the view\n"
                      << "axis. Expected: w = z_view = -5, and NDC x > 0 on the right, < 0 on the\n"
                      << "left, NDC y > 0 above, < 0 below (0 on the axis). Yours:\n"
                      << table.str() << diagnose_projection(m, c));
    CHECK(wrong == 0);
  }
}

TEST_CASE("A1T2 nearer points get larger NDC z: near plane +1 and far plane -1", "[A1T2]") {
  for (const projection_call& c : {course_call(), wide_call()}) {
    const Eigen::Matrix4f m = get_projection_matrix(c.fov, c.aspect, c.zNear, c.zFar);
    const std::vector<float> distances{c.zNear, 2 * c.zNear, 5, 20, c.zFar};  // nearest first
    std::ostringstream table;
    std::vector<float> z;
    for (float d : distances) {
      z.push_back(apply_and_divide(m, {0.1f, 0.1f, -d}).z());
      table << "    " << d << " in front -> NDC z = " << z.back() << "\n";
    }
    bool falling = true;
    for (size_t i = 1; i < z.size(); ++i) falling &= z[i] < z[i - 1];
    const bool near_right = std::abs(z.front() - 1) <= 1e-4f, far_right = std::abs(z.back() + 1) <= 1e-4f;
    INFO(call_name(c) << "\nNDC z must fall from +1 at the near plane to -1 at the far plane.\n"
                      << "  yours:\n"
                      << table.str() << (falling ? "" : "  Your z does not fall with distance: depth order is wrong.\n")
                      << diagnose_projection(m, c));
    CHECK((near_right && far_right && falling));
  }
}

namespace {

using lit_pixels = std::vector<bool>;  // index y * width + x

lit_pixels lit(const rst::rasterizer& r) {
  const int w = r.buffer_width(), h = r.buffer_height();
  lit_pixels out(size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) out[size_t(y) * w + x] = r.frame_buffer()[r.get_index(x, y)].sum() > 0;
  return out;
}

// How many pixels of `a` have no pixel of `b` within 1 pixel (in x and in y).
int pixels_far_from(const lit_pixels& a, const lit_pixels& b, int w, int h) {
  int count = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!a[size_t(y) * w + x]) continue;
      bool near = false;
      for (int dy = -1; dy <= 1 && !near; ++dy)
        for (int dx = -1; dx <= 1 && !near; ++dx) {
          const int nx = x + dx, ny = y + dy;
          near = nx >= 0 && ny >= 0 && nx < w && ny < h && b[size_t(ny) * w + nx];
        }
      if (!near) ++count;
    }
  return count;
}

// A coarse picture: one character per block x block pixels, '#' where any pixel is lit, top row first.
std::vector<std::string> thumbnail(const lit_pixels& p, int w, int h, int block) {
  std::vector<std::string> rows;
  for (int by = h / block - 1; by >= 0; --by) {
    std::string row;
    for (int bx = 0; bx < w / block; ++bx) {
      bool any = false;
      for (int y = by * block; y < (by + 1) * block && !any; ++y)
        for (int x = bx * block; x < (bx + 1) * block && !any; ++x) any = p[size_t(y) * w + x];
      row += any ? '#' : '.';
    }
    rows.push_back(row);
  }
  return rows;
}

std::string side_by_side(const std::vector<std::string>& yours, const std::vector<std::string>& expected) {
  std::ostringstream out;
  out << "  " << std::string(yours[0].size() > 5 ? yours[0].size() - 5 : 0, ' ') << "yours   expected\n";
  for (size_t i = 0; i < yours.size(); ++i) out << "  " << yours[i] << "   " << expected[i] << "\n";
  return out.str();
}

}  // namespace

TEST_CASE("A1T2 the course's triangle lands on the expected pixels", "[A1T2]") {
  // The A1 scene with the model matrix left out (identity): the triangle (2,0,-2), (0,2,-2),
  // (-2,0,-2), the camera at (0,0,5) looking down -z, get_projection_matrix(45, 1, 0.1, 50), 700 x 700.
  const std::vector<Eigen::Vector3f> triangle{{2, 0, -2}, {0, 2, -2}, {-2, 0, -2}};
  // Each vertex is 7 units in front of the camera; x_ndc = 2 / (7 tan 22.5°) = 0.68977.
  const std::vector<Eigen::Vector2f> expected_pixels{{591.421f, 350}, {350, 591.421f}, {108.579f, 350}};
  const projection_call c = course_call();
  const Eigen::Matrix4f projection = get_projection_matrix(c.fov, c.aspect, c.zNear, c.zFar);
  const Eigen::Matrix4f view = get_view_matrix(Eigen::Vector3f(0, 0, 5));

  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector4f clip =
        projection * view * Eigen::Vector4f(triangle[i].x(), triangle[i].y(), triangle[i].z(), 1);
    const Eigen::Vector3f screen = rst::viewport(clip.head<3>() / clip.w(), 700, 700);
    INFO("vertex " << i << " " << show_vector(triangle[i]) << " should land on the pixel position\n  "
                   << show_vector(expected_pixels[i]) << " (within 0.5 pixel)\n  yours: clip " << show_vector(clip)
                   << (clip.w() >= 0 ? " (w >= 0: behind the camera)" : "") << ",\n  screen "
                   << show_vector(screen.head<2>()) << "\n"
                   << diagnose_projection(projection, c));
    CHECK((screen.head<2>() - expected_pixels[i]).norm() <= 0.5f);
  }

  // The wireframe drawn with your matrix and with the expected one; a pixel counts as right when the
  // other picture has a lit pixel within 1 pixel of it (rounding can move a line by one pixel).
  auto render = [&](const Eigen::Matrix4f& p) {
    rst::rasterizer r(700, 700);
    const auto pos = r.load_positions(triangle);
    const auto ind = r.load_indices({{0, 1, 2}});
    r.set_view(view);
    r.set_projection(p);
    r.draw(pos, ind, rst::Primitive::Line);
    return lit(r);
  };
  const lit_pixels yours = render(projection), expected = render(c.expected);
  const int extra = pixels_far_from(yours, expected, 700, 700), missing = pixels_far_from(expected, yours, 700, 700);
  INFO("The wireframe, one character per 25 x 25 pixels ('#' = something drawn):\n"
       << side_by_side(thumbnail(yours, 700, 700, 25), thumbnail(expected, 700, 700, 25)) << "  " << missing
       << " expected pixels missing, " << extra << " extra pixels drawn.\n"
       << (std::find(yours.begin(), yours.end(), true) == yours.end()
               ? "  Nothing was drawn: the whole triangle was clipped away (w >= 0 is\n"
                 "  behind the camera; NDC z outside [-1, 1] is beyond the near or far plane).\n"
               : "")
       << diagnose_projection(projection, c));
  CHECK(missing == 0);
  CHECK(extra == 0);
}
