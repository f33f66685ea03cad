#include "evaluation/mistakes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>

#include "evaluation/data/call_results.h"
#include "evaluation/data/functions.h"
#include "drivers/projection_mistakes.h"

namespace grader {

namespace {

using nlohmann::json;

const char* const kPositiveNearFar =
    "This is the projection built with n = zNear and f = zFar (positive): the camera looks down -z, so the near and "
    "far planes are at n = -zNear and f = -zFar, both negative. With positive n and f, x and y come out with the "
    "wrong sign: the picture is turned by 180 degrees.";
const char* const kPositiveNearFarImage =
    "Your picture is the expected one turned by 180 degrees: the projection was built with n = zNear and f = zFar "
    "(positive). The camera looks down -z: use n = -zNear and f = -zFar.";
const char* const kPositiveNearFarZScale =
    "This is the projection built with n = zNear and f = zFar (positive) and the z scale 2 / (f - n): every point "
    "in front of the camera lands in front of the near plane (NDC z > 1) and is clipped away, so nothing is drawn "
    "(with positive n and f alone, the picture would be turned by 180 degrees). The camera looks down -z: use n = "
    "-zNear, f = -zFar, and the orthographic z scale 2 / (n - f).";
const char* const kDegrees =
    "This is what the angle gives when it is taken as radians: std::cos and std::sin take radians, and the angle is "
    "in degrees. Convert it: angle * M_PI / 180.";
const char* const kDegreesFov =
    "This is the projection with eye_fov taken as radians: std::tan takes radians, and eye_fov is in degrees. Use "
    "t = tan(eye_fov / 2 * M_PI / 180) * |n|.";
const char* const kFovNotHalved =
    "This is the projection with t = tan(eye_fov) * |n|: eye_fov is the whole vertical angle, from the bottom "
    "of the image to its top, and t is the top, half of it: t = tan(eye_fov / 2 * M_PI / 180) * |n|.";
const char* const kAspectInverted =
    "This is the projection with the aspect ratio inverted, r = t / aspect: aspect_ratio is width / height, so "
    "the right edge is r = aspect_ratio * t.";
const char* const kProjectionNegated =
    "This is the expected matrix times -1 (its last row is (0 0 -1 0)). In this kit, as in the lecture, n = "
    "-zNear and f = -zFar and the last row is (0 0 1 0), so w = z is negative in front of the camera; with the "
    "matrix negated every point has w > 0, which is behind the camera, and the triangle is clipped away.";
const char* const kZRowFlipped =
    "This is the projection with its z row negated: the near plane maps to NDC z = -1 and the far plane to +1. "
    "The lecture's matrix with n = -zNear and f = -zFar maps near to +1 and far to -1 "
    "(docs/students/conventions.md), and the depth test relies on it.";
const char* const kOpenGLProjection =
    "This is OpenGL's perspective matrix (gluPerspective: last row (0 0 -1 0), near at NDC z = -1). This kit "
    "follows the lecture: M_ortho * M_persp->ortho with n = -zNear and f = -zFar, last row (0 0 1 0), near at "
    "NDC z = +1 (docs/students/conventions.md); with OpenGL's matrix every point is clipped away as behind the "
    "camera.";
const char* const kAxisNotNormalised =
    "This is Rodrigues' formula with the axis used as given: n n^T and the cross-product matrix [n]x are a "
    "rotation only for a unit axis, and the tests pass axes such as (0, 3, 4). Normalise it first: n = "
    "axis.normalized().";
const char* const kTransposed =
    "This is the rotation by -angle (the transposed matrix): the minus sign is on the wrong sin. Counter-clockwise "
    "is [cos -sin; sin cos].";
const char* const kClockwise =
    "This is what a one-sided inside test gives: clockwise triangles are rejected. A point is inside when the three "
    "edge tests have the same sign, all positive (counter-clockwise) or all negative (clockwise).";
const char* const kTiesInclusive =
    "Your inside test counts a point exactly on an edge as inside (>= 0 on every edge), so a point on an edge "
    "that two triangles share is inside both. That is consistent, and the lectures teach no tie rule; the "
    "top-left rule (docs/students/conventions.md) gives such a point to exactly one of the two triangles.";
const char* const kTiesStrict =
    "Your inside test counts a point exactly on an edge as outside (> 0 on every edge), so a point on an edge "
    "that two triangles share is inside neither. That is consistent, and the lectures teach no tie rule; the "
    "top-left rule (docs/students/conventions.md) gives such a point to exactly one of the two triangles.";
const char* const kHalfPixel =
    "This is what sampling at the pixel corner (x, y) instead of its centre (x + 0.5, y + 0.5) gives: the "
    "triangles move by half a pixel. Sample at the centre, and do not truncate the sample position to int.";
const char* const kInsideAddsHalf =
    "This is insideTriangle testing (x + 0.5, y + 0.5) instead of the point it is given: the course skeleton's "
    "insideTriangle takes a pixel's integer coordinates, so solutions add the half pixel inside it. In this kit "
    "insideTriangle(x, y, v) takes the sample point itself (rasterize_triangle passes the centre x + 0.5, "
    "y + 0.5, and MSAA passes each sample): test (x, y) as given.";
const char* const kDepthReversed =
    "This is the picture with the depth order inverted: the farther triangle wins. It is what the course "
    "skeleton's convention gives here: its viewport stores the near plane as the larger depth, so its solutions "
    "negate z or compare the other way. In this kit smaller depth is closer and the depth buffer starts at +inf: "
    "draw when depth < depth_buf[get_index(x, y)], with the depth as interpolated.";
const char* const kNoDepthTest =
    "This is the picture with no depth test: every covered pixel is written, so where triangles overlap the one "
    "drawn last wins, whichever is nearer. Compare before you write: draw only when depth < "
    "depth_buf[get_index(x, y)], and store the depth then.";
const char* const kDepthNeverPasses =
    "Nothing passed the depth test: the depth buffer starts at +inf and smaller depth is closer, so a test such as "
    "depth > depth_buf[get_index(x, y)] is never true. Draw when depth < depth_buf[get_index(x, y)]. (Or "
    "rasterize_triangle is still the stub, which draws nothing.)";
const char* const kWReciprocalDepth =
    "This is the depth interpolated with the course skeleton's w_reciprocal hint, z = sum(alpha_i z_i / w_i) / "
    "sum(alpha_i / w_i), on this kit's Triangle, whose w is the real clip-space w (the skeleton's is 1, so there "
    "the hint does nothing). Depth after the perspective divide is already affine on screen: interpolate it "
    "with the plain weights, alpha * z0 + beta * z1 + gamma * z2 (A2 handout, step 3).";
const char* const kBlackEdges =
    "This is per-triangle blending (\"black edges\"): one depth and one colour per pixel, the colour scaled by the "
    "covered fraction, which mixes in the black background, also along edges that two triangles share. Keep a "
    "depth and a colour per sample (sample_depth, set_sample).";

const char* const kMsaaColourTimesCoverage =
    "This is MSAA with each sample's colour scaled by the covered fraction of the pixel (t.getColor() * count / "
    "n given to set_sample): coverage is then counted twice, since the resolve already averages the samples, and "
    "every edge is darkened, also the edge that two triangles share. Give a covered sample the triangle's colour "
    "as it is.";
const char* const kMsaaSampleIndexOverlap =
    "This is MSAA with sample s of pixel (x, y) stored at get_index(x, y) + s: the samples of neighbouring pixels "
    "share cells, and the resolve reads each pixel's n samples from get_index(x, y) * n + s, where other pixels' "
    "samples are, so the picture comes out squeezed and torn. Use sample_depth(x, y, s) and set_sample(x, y, s, "
    "colour), or the index get_sample_index(x, y, s).";
const char* const kMissingNormalisation =
    "This is Blinn-Phong with no vector made unit length: n as interpolated, l = light - point, v = eye - point and "
    "h = l + v. Dot products of such vectors are not cosines (l is about 30 units long here), so the diffuse and "
    "specular terms blow up. Normalise n, l, v and h.";
const char* const kHalfVectorWrong =
    "This is Blinn-Phong with the half vector built from the view direction pointing away from the eye, "
    "h = unit(l - v): v must go from the point TO the eye, v = unit(eye_pos - point), and h = unit(l + v).";
const char* const kHalfVectorUnnormalised =
    "This is Blinn-Phong with the half vector not made unit length: h = l + v with l and v unit vectors is up to 2 "
    "long, so n.h goes above 1 and pow(n.h, p) with p = 150 explodes into a huge highlight. Use h = (l + v) "
    "normalised.";
const char* const kNoDistanceFalloff =
    "This is Blinn-Phong without the distance falloff: the light arriving at the point is its intensity / r^2, "
    "with r the distance from the light to the point (here about 30 units, so r^2 is about 900). Divide the "
    "light's intensity by r^2 before the diffuse and specular terms.";
const char* const kAmbientPerLight =
    "This is the course skeleton's convention: the ambient term added inside the light loop, once per light, as "
    "its TODO invites; with the two lights every channel is off by ka * amb_light_intensity * 255 = 12.75. The "
    "kit's handout asks for the lecture's formula, the ambient term once: add it before the loop.";
const char* const kCourseEyePosition =
    "This is the course skeleton's convention: the eye at (0, 0, 10) against view-space points, which puts the "
    "viewer 20 units behind the camera and moves the highlights. The kit's handout asks for the eye at the "
    "view-space origin, a3_shading::eye_pos = (0, 0, 0), where the camera is in view space.";
const char* const kCourseLighting =
    "This is the course skeleton's lighting, both of its conventions: the eye at (0, 0, 10) against view-space "
    "points and the ambient term added inside the light loop, once per light. The kit's handout asks for the eye "
    "at the view-space origin, a3_shading::eye_pos = (0, 0, 0), and the ambient term once, before the loop.";
const char* const kCourseTangent =
    "This is the course skeleton's convention: the tangent t = (x y / sqrt(x^2 + z^2), sqrt(x^2 + z^2), "
    "z y / sqrt(x^2 + z^2)), which is not perpendicular to the normal off the equator and points along v. The "
    "kit's handout asks for T = normalize(y_axis x n), B = n x T (README.md, \"The TBN matrix\").";
const char* const kCourseDisplacementHeight =
    "This is the course skeleton's convention: the point moved by kn * n * h(u, v), with heights up to "
    "sqrt(3) * 255, so by up to 44 units, past the camera and the lights. The kit's handout asks for "
    "kn * n * h(u, v) / 255.";
const char* const kNormalNotNormalised =
    "This is the interpolated normal handed to the shader as it is: between the vertices it is shorter than 1. "
    "The shaders' contract (a3.h, as the course's rasterizer does) is that payload.normal arrives unit length: "
    "normalise it once, in rasterize_triangle; a shader that normalises it itself hides it there only, and "
    "every other shader gets it wrong.";
const char* const kVNotFlipped =
    "This is the texture read upside down: v = 0 is the BOTTOM of the image and its row 0 the top, so the row "
    "is (1 - v) * height, not v * height: y = (1 - v) * height - 0.5 in texel-centre units.";
const char* const kVFlippedTwice =
    "This is the texture read upside down: getColor(u, v) takes v as it is (v = 0 at the bottom of the image) "
    "and turns it into the image's row itself. Pass payload.tex_coords as they are, not 1 - v.";
const char* const kBilinearWeightsSwapped =
    "This is bilinear interpolation with each weight on the wrong texel: with s = x - i0, texel i0 gets 1 - s "
    "and texel i0 + 1 gets s (lerp(s, c0, c1) = c0 + s (c1 - c0)), and the same with t in y. At a texel centre "
    "you then get its neighbour instead of the texel.";
const char* const kBilinearHalfTexelOff =
    "This is bilinear interpolation half a texel off: texel centres are at (i + 0.5) / width, so in texel-centre "
    "units x = u * width - 0.5 and y = (1 - v) * height - 0.5. Without the - 0.5 the texture moves by half a "
    "texel, and at a texel centre you get a mix of two texels.";
const char* const kSpecularUnclamped =
    "This is Blinn-Phong with the specular term pow(n.h, p) without max(0, n.h): p = 150 is even, so a normal "
    "facing away from the half vector gets a highlight. Use pow(max(0, n.h), p).";
const char* const kAffine =
    "This is affine (screen-space) interpolation: the barycentric weights used as they are. The attributes are "
    "affine in view space, not on screen: weigh each vertex by alpha / w0, beta / w1, gamma / w2 and divide by their "
    "sum (perspective_interpolation.h), with w = Triangle::w.";

bool has_task(const test_spec& t, const std::string& task) {
  return std::find(t.tasks.begin(), t.tasks.end(), task) != t.tasks.end();
}

json with_calls(const json& input, const std::function<json(json)>& change) {
  json out = input;
  if (out.contains("calls"))
    for (json& args : out["calls"]) args = change(args);
  else
    out["args"] = change(out["args"]);
  return out;
}

bool clockwise(const json& v) { return triangle_from_vertices(v).signed_area() < 0; }
bool counter_clockwise(const json& v) { return triangle_from_vertices(v).signed_area() > 0; }

json degenerate(const json& v) { return json::array({v[0], v[0], v[0]}); }

// A call whose angle argument is not zero everywhere: the angle in degrees taken as radians,
// and the rotation by -angle.
void add_angle_mistakes(const test_spec& t, const function_info& f, std::vector<mistake_model>& out) {
  if (f.angle_arg < 0) return;
  bool nonzero = false;
  const size_t n = call_count(t.input);
  for (size_t i = 0; i < n; ++i) nonzero = nonzero || call_args(t.input, i)[f.angle_arg].get<double>() != 0;
  if (!nonzero) return;
  const int a = f.angle_arg;
  out.push_back({"degrees_as_radians", kDegrees, with_calls(t.input, [a](json args) {
                   args[a] = args[a].get<double>() * 180.0 / M_PI;
                   return args;
                 })});
  out.push_back({"transposed_rotation", kTransposed, with_calls(t.input, [a](json args) {
                   args[a] = -args[a].get<double>();
                   return args;
                 })});
}

// A model run by the driver's function `driver_function` on each call's arguments with `extra`
// appended (a3_driver.cpp: shader_mistake, bilinear_mistake).
mistake_model driver_mistake(const test_spec& t, const std::string& driver_function, const json& extra,
                             const char* id, const char* message) {
  json input = with_calls(t.input, [&extra](json args) {
    for (const json& e : extra) args.push_back(e);
    return args;
  });
  input["function"] = driver_function;
  return {id, message, input};
}

// A model of a texture lookup read upside down: the call's v (at index v_arg, or of the (u, v) at
// uv_arg) replaced by 1 - v.
mistake_model upside_down(const test_spec& t, int uv_arg, int v_arg, const char* id, const char* message) {
  return {id, message, with_calls(t.input, [uv_arg, v_arg](json args) {
            json& v = uv_arg >= 0 ? args[uv_arg][1] : args[v_arg];
            v = 1.0 - v.get<double>();
            return args;
          })};
}

// A3's shaders and bilinear lookup: the lighting mistakes and the course skeleton's conventions in
// the shaders that light (Blinn-Phong, copied into A3T3 and A3T5 as the course's shaders are),
// the course's bump mapping, a texture read upside down, the bilinear mistakes.
void add_a3_call_mistakes(const test_spec& t, const function_info& f, std::vector<mistake_model>& out) {
  const std::string& shader = f.name;
  if (shader == "phong_fragment_shader" || shader == "texture_fragment_shader" ||
      shader == "displacement_fragment_shader") {
    for (const auto& [id, message] :
         {std::pair{"missing_normalisation", kMissingNormalisation}, std::pair{"half_vector_wrong", kHalfVectorWrong},
          std::pair{"half_vector_unnormalised", kHalfVectorUnnormalised},
          std::pair{"specular_unclamped", kSpecularUnclamped}, std::pair{"no_distance_falloff", kNoDistanceFalloff},
          std::pair{"ambient_per_light", kAmbientPerLight}, std::pair{"course_eye_position", kCourseEyePosition},
          std::pair{"course_lighting", kCourseLighting}})
      out.push_back(driver_mistake(t, "shader_mistake", json::array({shader, id}), id, message));
  }
  if (shader == "bump_fragment_shader" || shader == "displacement_fragment_shader")
    out.push_back(driver_mistake(t, "shader_mistake", json::array({shader, "course_tangent"}), "course_tangent",
                                 kCourseTangent));
  if (shader == "displacement_fragment_shader")
    out.push_back(driver_mistake(t, "shader_mistake", json::array({shader, "course_displacement_height"}),
                                 "course_displacement_height", kCourseDisplacementHeight));
  if (shader == "texture_fragment_shader") out.push_back(upside_down(t, 2, -1, "v_flipped_twice", kVFlippedTwice));
  if (shader == "getColorBilinear") {
    out.push_back(upside_down(t, -1, 2, "v_not_flipped", kVNotFlipped));
    for (const auto& [id, message] : {std::pair{"bilinear_weights_swapped", kBilinearWeightsSwapped},
                                      std::pair{"bilinear_half_texel_off", kBilinearHalfTexelOff}})
      out.push_back(driver_mistake(t, "bilinear_mistake", json::array({id}), id, message));
  }
}

// The change to one call's arguments of an inside test that makes its clockwise triangles
// degenerate (so nothing is inside them), noting in cw and ccw which windings it met.
std::function<json(json)> clockwise_dropper(const std::string& function, bool& cw, bool& ccw) {
  if (function == "point_in_triangle") {
    auto tri = [](const json& args) {
      return json::array({json::array({args[1][0], args[1][1], 0}), json::array({args[2][0], args[2][1], 0}),
                          json::array({args[3][0], args[3][1], 0})});
    };
    return [&cw, &ccw, tri](json args) {
      const json v = tri(args);
      if (clockwise(v)) {
        cw = true;
        args[2] = args[1];
        args[3] = args[1];
      } else if (counter_clockwise(v)) {
        ccw = true;
      }
      return args;
    };
  }
  if (function == "insideTriangle") {
    return [&cw, &ccw](json args) {
      if (clockwise(args[2])) {
        cw = true;
        args[2] = degenerate(args[2]);
      } else if (counter_clockwise(args[2])) {
        ccw = true;
      }
      return args;
    };
  }
  return [&cw, &ccw](json args) {
    for (json& v : args[2])
      if (clockwise(v)) {
        cw = true;
        v = degenerate(v);
      } else if (counter_clockwise(v)) {
        ccw = true;
      }
    return args;
  };
}

// An inside test of A2 that adds the half pixel itself: the reference asked about (x + 0.5, y + 0.5).
void add_inside_adds_half(const test_spec& t, const function_info& f, std::vector<mistake_model>& out) {
  if (f.name != "insideTriangle" && f.name != "count_inside") return;
  out.push_back({"inside_adds_half", kInsideAddsHalf, with_calls(t.input, [](json args) {
                   args[0] = args[0].get<double>() + 0.5;
                   args[1] = args[1].get<double>() + 0.5;
                   return args;
                 })});
}

// A call of an inside test with triangles of both windings: the clockwise ones rejected.
void add_clockwise_call_mistake(const test_spec& t, const function_info& f, std::vector<mistake_model>& out) {
  bool cw = false, ccw = false;
  json input = with_calls(t.input, clockwise_dropper(f.name, cw, ccw));
  if (cw && ccw) out.push_back({"clockwise_rejected", kClockwise, input});
}

// The messages of the projection mistakes of drivers/projection_mistakes.h, in its order.
std::vector<std::pair<const char*, const char*>> projection_messages() {
  return {{"fov_not_halved", kFovNotHalved},
          {"aspect_inverted", kAspectInverted},
          {"projection_negated", kProjectionNegated},
          {"z_row_flipped", kZRowFlipped},
          {"opengl_projection", kOpenGLProjection}};
}

// Whether (x, y) is inside the triangle by the three edge functions in double, ties (a zero edge
// function) inside (inclusive) or outside; a triangle of zero area contains nothing when strict.
bool inside_with_ties(double x, double y, const json& v, bool inclusive) {
  double e[3];
  for (int i = 0; i < 3; ++i) {
    const json &a = v[i], &b = v[(i + 1) % 3];
    const double ax = a[0], ay = a[1], bx = b[0], by = b[1];
    e[i] = (bx - ax) * (y - ay) - (by - ay) * (x - ax);
  }
  if (inclusive) return (e[0] >= 0 && e[1] >= 0 && e[2] >= 0) || (e[0] <= 0 && e[1] <= 0 && e[2] <= 0);
  return (e[0] > 0 && e[1] > 0 && e[2] > 0) || (e[0] < 0 && e[1] < 0 && e[2] < 0);
}

// A tie test (the top-left convention): the answers of a consistent inclusive or strict inside test.
void add_tie_mistakes(const test_spec& t, const function_info& f, std::vector<mistake_model>& out) {
  if (t.convention != "top-left" || (f.name != "count_inside" && f.name != "insideTriangle")) return;
  out.push_back({"ties_inclusive", kTiesInclusive, nullptr});
  out.push_back({"ties_strict", kTiesStrict, nullptr});
}

// The output of a tie model: each call answered by inside_with_ties.
driver_output tie_model_output(const mistake_model& model, const test_spec& test) {
  const bool inclusive = model.id == "ties_inclusive";
  const bool counting = test.input.value("function", "") == "count_inside";
  json results = json::array();
  for (size_t i = 0; i < call_count(test.input); ++i) {
    const json& a = call_args(test.input, i);
    const double x = a[0], y = a[1];
    if (!counting) {
      results.push_back(json{{"value", inside_with_ties(x, y, a[2], inclusive)}});
      continue;
    }
    int n = 0;
    for (const json& tri : a[2]) n += inside_with_ties(x, y, tri, inclusive);
    results.push_back(json{{"value", n}});
  }
  driver_output out;
  out.doc = json{{"kind", "call"}, {"results", results}};
  return out;
}

// get_rotation with an axis that is not unit length: the axis used as given (rotation_output).
void add_rotation_mistakes(const test_spec& t, std::vector<mistake_model>& out) {
  for (size_t i = 0; i < call_count(t.input); ++i) {
    const json& axis = call_args(t.input, i)[0];
    const double n = std::hypot(axis[0].get<double>(), axis[1].get<double>(), axis[2].get<double>());
    if (n > 0 && std::abs(n - 1) > 1e-6) {
      out.push_back({"axis_not_normalised", kAxisNotNormalised, nullptr});
      return;
    }
  }
}

// Rodrigues' rotation by angle degrees about the axis n as given (not normalised).
Eigen::Matrix4d rotation_about_raw_axis(const Eigen::Vector3d& n, double angle) {
  const double a = angle * M_PI / 180.0;
  Eigen::Matrix3d cross;
  // clang-format off
  cross << 0, -n.z(), n.y(),
           n.z(), 0, -n.x(),
           -n.y(), n.x(), 0;
  // clang-format on
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = std::cos(a) * Eigen::Matrix3d::Identity() + (1 - std::cos(a)) * n * n.transpose() +
                        std::sin(a) * cross;
  return m;
}

json matrix_json(const Eigen::Matrix4d& p) {
  json value = json::array();
  for (int r = 0; r < 4; ++r) value.push_back(json::array({p(r, 0), p(r, 1), p(r, 2), p(r, 3)}));
  return value;
}

// The output of axis_not_normalised: each call's matrix with the axis as given, where the
// reference answers (it throws for the zero axis).
driver_output rotation_output(const test_spec& test, const driver_output& expected) {
  const std::vector<call_result> ref = call_results(expected.doc);
  json results = json::array();
  for (size_t i = 0; i < ref.size(); ++i) {
    const json& a = call_args(test.input, i);
    if (ref[i].threw) {
      results.push_back(json{{"threw", ref[i].message}});
      continue;
    }
    const Eigen::Vector3d axis(a[0][0].get<double>(), a[0][1].get<double>(), a[0][2].get<double>());
    results.push_back(json{{"value", matrix_json(rotation_about_raw_axis(axis, a[1].get<double>()))}});
  }
  driver_output out;
  out.doc = json{{"kind", "call"}, {"results", results}};
  return out;
}

void add_call_mistakes(const test_spec& t, std::vector<mistake_model>& out) {
  const function_info* f = find_function(t.assignment, t.input.value("function", ""));
  if (!f) return;
  add_angle_mistakes(t, *f, out);
  if (f->name == "get_rotation") add_rotation_mistakes(t, out);
  if (t.assignment == "a3") add_a3_call_mistakes(t, *f, out);
  if (f->name == "get_projection_matrix" || f->name == "project_to_ndc") {
    out.push_back({"positive_near_far", kPositiveNearFar, nullptr});
    out.push_back({"positive_near_far_z_scale", kPositiveNearFarZScale, nullptr});
    out.push_back({"degrees_as_radians", kDegreesFov, nullptr});
    for (const auto& [id, message] : projection_messages()) out.push_back({id, message, nullptr});
  }
  if (f->name == "insideTriangle" || f->name == "count_inside" || f->name == "point_in_triangle")
    add_clockwise_call_mistake(t, *f, out);
  add_inside_adds_half(t, *f, out);
  add_tie_mistakes(t, *f, out);
}

void add_msaa_mistakes(std::vector<mistake_model>& out) {
  out.push_back({"msaa_black_edges", kBlackEdges, nullptr});
  out.push_back({"msaa_colour_times_coverage", kMsaaColourTimesCoverage, nullptr});
  out.push_back({"msaa_sample_index_overlap", kMsaaSampleIndexOverlap, nullptr});
}

void add_screen_triangle_mistakes(const test_spec& t, std::vector<mistake_model>& out) {
  const int samples = t.input.value("samples", 1);
  const json& tris = t.input["triangles"];
  bool cw = false, ccw = false;
  json kept = json::array();
  for (const json& tri : tris) {
    if (clockwise(tri["v"])) {
      cw = true;
      continue;
    }
    ccw = ccw || counter_clockwise(tri["v"]);
    kept.push_back(tri);
  }
  if (cw && ccw) {
    json input = t.input;
    input["triangles"] = kept;
    out.push_back({"clockwise_rejected", kClockwise, input});
  }
  if (samples == 1) {
    json input = t.input;
    for (json& tri : input["triangles"])
      for (json& v : tri["v"]) {
        v[0] = v[0].get<double>() + 0.5;
        v[1] = v[1].get<double>() + 0.5;
      }
    out.push_back({"half_pixel_off", kHalfPixel, input});
  }
  if (tris.size() >= 2) {
    json input = t.input;
    for (json& tri : input["triangles"])
      for (json& v : tri["v"]) v[2] = 1.0 - v[2].get<double>();
    out.push_back({"depth_reversed", kDepthReversed, input});
    if (samples == 1) {
      json last_wins = t.input;
      last_wins["no_depth_test"] = true;
      out.push_back({"no_depth_test", kNoDepthTest, last_wins});
    }
  }
  if (samples > 1) add_msaa_mistakes(out);
}

void add_shaded_triangle_mistakes(const test_spec& t, std::vector<mistake_model>& out) {
  json input = t.input;
  bool perspective = false;
  for (json& tri : input["triangles"]) {
    perspective = perspective || tri["w"][0] != tri["w"][1] || tri["w"][0] != tri["w"][2];
    tri["w"] = json::array({1, 1, 1});
  }
  if (perspective) out.push_back({"affine_interpolation", kAffine, input});
  // Sampled at the pixel corner (x, y): the attributes of the triangle moved by half a pixel.
  json corner = t.input;
  for (json& tri : corner["triangles"])
    for (json& v : tri["v"]) {
      v[0] = v[0].get<double>() + 0.5;
      v[1] = v[1].get<double>() + 0.5;
    }
  out.push_back({"half_pixel_off", kHalfPixel, corner});
  // The normal shown as it arrives, not normalised: the colours interpolate as the normal does
  // (same weights), so the vertices' colours (n + 1) / 2 shown as colours are the unnormalised
  // interpolation shown as a normal.
  if (t.input.value("shader", "") == "normal_raw") {
    json raw = t.input;
    raw["shader"] = "color";
    for (json& tri : raw["triangles"]) {
      json colors = json::array();
      for (const json& n : tri["normals"])
        colors.push_back(json::array({(n[0].get<double>() + 1) / 2 * 255, (n[1].get<double>() + 1) / 2 * 255,
                                      (n[2].get<double>() + 1) / 2 * 255}));
      tri["colors"] = colors;
    }
    out.push_back({"normal_not_normalised", kNormalNotNormalised, raw});
  }
}

// A wireframe scene: the projection and rotation mistakes, where the student's code draws them.
void add_wireframe_scene_mistakes(const test_spec& t, std::vector<mistake_model>& out) {
  if (has_task(t, "A1T2")) {
    out.push_back({"positive_near_far", kPositiveNearFarImage, nullptr});
    out.push_back({"positive_near_far_z_scale", kPositiveNearFarZScale, nullptr});  // nothing drawn
    for (const auto& [id, message] : projection_messages()) {
      json input = t.input;
      input["projection_mistake"] = id;
      out.push_back({id, message, input});
    }
  }
  const bool rotation_is_students = t.input.contains("rotation_axis") ? has_task(t, "A1T3") : has_task(t, "A1T1");
  if (rotation_is_students && t.input.value("angle", 0.0) != 0) {
    json d = t.input, tr = t.input;
    d["angle"] = t.input["angle"].get<double>() * 180.0 / M_PI;
    tr["angle"] = -t.input["angle"].get<double>();
    out.push_back({"degrees_as_radians", kDegrees, d});
    out.push_back({"transposed_rotation", kTransposed, tr});
  }
}

// A filled scene: the rasterizer's mistakes, as transforms of the screen triangles.
void add_filled_scene_mistakes(const test_spec& t, std::vector<mistake_model>& out) {
  const int samples = t.scene->samples;
  auto transformed = [&](const char* key, json value) {
    json input = t.input;
    input["transform_screen"][key] = std::move(value);
    return input;
  };
  out.push_back({"clockwise_rejected", kClockwise, transformed("drop_clockwise", true)});
  if (samples == 1) out.push_back({"half_pixel_off", kHalfPixel, transformed("offset", json::array({0.5, 0.5}))});
  if (t.scene->triangles >= 2) {
    out.push_back({"depth_reversed", kDepthReversed, transformed("depth_reversed", true)});
    if (samples == 1) out.push_back({"no_depth_test", kNoDepthTest, transformed("no_depth_test", true)});
  }
  if (samples == 1 && t.metric.params.contains("depth_tolerance"))
    out.push_back({"w_reciprocal_depth", kWReciprocalDepth, nullptr, true});
  if (samples > 1) add_msaa_mistakes(out);
}

}  // namespace

const std::vector<std::string>& convention_models() {
  static const std::vector<std::string> ids{"depth_reversed",  "ambient_per_light", "course_eye_position",
                                            "course_lighting", "course_tangent",    "course_displacement_height"};
  return ids;
}

std::vector<mistake_model> mistakes_for(const test_spec& t) {
  std::vector<mistake_model> out;
  const std::string kind = t.input.value("kind", "");
  if (kind == "call")
    add_call_mistakes(t, out);
  else if (kind == "screen_triangles")
    add_screen_triangle_mistakes(t, out);
  else if (kind == "shaded_triangles")
    add_shaded_triangle_mistakes(t, out);
  else if (kind == "scene" && t.scene->filled)
    add_filled_scene_mistakes(t, out);
  else if (kind == "scene")
    add_wireframe_scene_mistakes(t, out);
  return out;
}

Eigen::Matrix4d lecture_projection(double fov, double aspect, double n, double f, bool fov_as_radians) {
  const double half = fov_as_radians ? fov / 2 : fov * M_PI / 360.0;
  const double t = std::tan(half) * std::abs(n), b = -t, r = aspect * t, l = -r;
  Eigen::Matrix4d persp;
  // clang-format off
  persp << n, 0, 0, 0,
           0, n, 0, 0,
           0, 0, n + f, -n * f,
           0, 0, 1, 0;
  // clang-format on
  Eigen::Matrix4d scale = Eigen::Matrix4d::Identity();
  scale.diagonal() << 2 / (r - l), 2 / (t - b), 2 / (n - f), 1;
  Eigen::Matrix4d translate = Eigen::Matrix4d::Identity();
  translate.block<3, 1>(0, 3) << -(r + l) / 2, -(t + b) / 2, -(n + f) / 2;
  return scale * translate * persp;
}

namespace {

// The pixels of a triangle's bounding box, clamped to the image: x0..x1, y0..y1 inclusive.
std::array<int, 4> pixel_box(const screen_triangle& t, int width, int height) {
  return {std::max(0, int(std::floor(std::min({t.v[0].x(), t.v[1].x(), t.v[2].x()})))),
          std::min(width - 1, int(std::floor(std::max({t.v[0].x(), t.v[1].x(), t.v[2].x()})))),
          std::max(0, int(std::floor(std::min({t.v[0].y(), t.v[1].y(), t.v[2].y()})))),
          std::min(height - 1, int(std::floor(std::max({t.v[0].y(), t.v[1].y(), t.v[2].y()}))))};
}

}  // namespace

image_data one_depth_per_pixel_image(const std::vector<screen_triangle>& triangles, int width, int height, int samples,
                                     model_depth depth) {
  image_data img;
  img.width = width;
  img.height = height;
  img.color.assign(size_t(width) * height * 3, 0.0f);
  img.depth.assign(size_t(width) * height, std::numeric_limits<float>::infinity());
  const std::vector<Eigen::Vector2d> offsets = sample_offsets(samples);
  for (const screen_triangle& t : triangles) {
    if (t.signed_area() == 0) continue;
    const auto [x0, x1, y0, y1] = pixel_box(t, width, height);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        int count = 0;
        for (const Eigen::Vector2d& o : offsets) count += t.inside(x + o.x(), y + o.y()) ? 1 : 0;
        if (count == 0) continue;
        // In float, as a submission stores it: two triangles at one depth tie, and the first stays.
        const float d = float(depth == model_depth::plane ? t.depth_at(x + 0.5, y + 0.5)
                                                          : t.depth_w_reciprocal(x + 0.5, y + 0.5));
        const size_t i = img.index(x, y);
        if (!(d < img.depth[i])) continue;
        img.depth[i] = d;
        for (int c = 0; c < 3; ++c) img.color[i * 3 + c] = float(t.color[c] * count / double(offsets.size()));
      }
  }
  return img;
}

image_data colour_times_coverage_image(const std::vector<screen_triangle>& triangles, int width, int height,
                                      int samples) {
  const std::vector<Eigen::Vector2d> offsets = sample_offsets(samples);
  const size_t n = offsets.size(), pixels = size_t(width) * height;
  std::vector<Eigen::Vector3f> colour(pixels * n, Eigen::Vector3f::Zero());
  std::vector<float> depth(pixels * n, std::numeric_limits<float>::infinity());
  for (const screen_triangle& t : triangles) {
    if (t.signed_area() == 0) continue;
    const auto [x0, x1, y0, y1] = pixel_box(t, width, height);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const size_t p = size_t(y) * width + x;
        size_t covered = 0;
        for (const Eigen::Vector2d& o : offsets) covered += t.inside(x + o.x(), y + o.y()) ? 1 : 0;
        const double scale = double(covered) / n;
        for (size_t s = 0; s < n; ++s) {
          const double sx = x + offsets[s].x(), sy = y + offsets[s].y();
          if (!t.inside(sx, sy)) continue;
          const float d = float(t.depth_at(sx, sy));  // in float, as a submission stores it
          float& stored = depth[p * n + s];
          if (!(d < stored)) continue;
          stored = d;
          colour[p * n + s] = (t.color * scale).cast<float>();
        }
      }
  }
  image_data img;
  img.width = width;
  img.height = height;
  img.color.assign(pixels * 3, 0.0f);
  img.depth.assign(pixels, std::numeric_limits<float>::infinity());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const size_t p = size_t(y) * width + x, i = img.index(x, y);
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (size_t s = 0; s < n; ++s) sum += colour[p * n + s];
      for (int c = 0; c < 3; ++c) img.color[i * 3 + c] = sum[c] / float(n);
    }
  return img;
}

image_data sample_index_overlap_image(const std::vector<screen_triangle>& triangles, int width, int height,
                                      int samples) {
  const std::vector<Eigen::Vector2d> offsets = sample_offsets(samples);
  const size_t n = offsets.size(), pixels = size_t(width) * height;
  std::vector<Eigen::Vector3f> colour(pixels * n, Eigen::Vector3f::Zero());
  std::vector<float> depth(pixels * n, std::numeric_limits<float>::infinity());
  auto get_index = [&](int x, int y) { return size_t(height - 1 - y) * width + x; };
  for (screen_triangle t : triangles) {
    // The vertices as the submission has them, in float: a sample within a rounding of an edge
    // lands in another pixel's cell here, where no ambiguity of the test covers it.
    for (Eigen::Vector3d& p : t.v) p = p.cast<float>().cast<double>();
    if (t.signed_area() == 0) continue;
    const auto [x0, x1, y0, y1] = pixel_box(t, width, height);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        for (size_t s = 0; s < n; ++s) {
          const double sx = x + offsets[s].x(), sy = y + offsets[s].y();
          if (!t.inside_top_left(sx, sy)) continue;  // the reference's insideTriangle, A2T1 being upstream
          const float d = float(t.depth_at(sx, sy));
          const size_t cell = get_index(x, y) + s;
          if (!(d < depth[cell])) continue;
          depth[cell] = d;
          colour[cell] = t.color.cast<float>();
        }
  }
  image_data img;
  img.width = width;
  img.height = height;
  img.color.assign(pixels * 3, 0.0f);
  img.depth.assign(pixels, std::numeric_limits<float>::infinity());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const size_t p = get_index(x, y), i = img.index(x, y);
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (size_t s = 0; s < n; ++s) sum += colour[p * n + s];
      for (int c = 0; c < 3; ++c) img.color[i * 3 + c] = sum[c] / float(n);
    }
  return img;
}

std::optional<driver_output> output_model(const mistake_model& model, const test_spec& test,
                                          const driver_output& expected) {
  if (!model.input.is_null()) return std::nullopt;
  const std::string kind = test.input.value("kind", "");
  if (kind == "call" && (model.id == "ties_inclusive" || model.id == "ties_strict")) return tie_model_output(model, test);
  if (kind == "call" && model.id == "axis_not_normalised") return rotation_output(test, expected);
  driver_output out;
  if (kind == "call" && (model.id == "positive_near_far" || model.id == "positive_near_far_z_scale" ||
                         model.id == "degrees_as_radians" || driver::is_projection_mistake(model.id))) {
    const std::string f = test.input.value("function", "");
    const bool positive = model.id == "positive_near_far" || model.id == "positive_near_far_z_scale";
    const std::vector<call_result> ref = call_results(expected.doc);
    json results = json::array();
    for (size_t i = 0; i < ref.size(); ++i) {
      const json& a = call_args(test.input, i);
      if (ref[i].threw) {
        results.push_back(json{{"threw", ref[i].message}});
        continue;
      }
      const double near = a[2].get<double>(), far = a[3].get<double>();
      Eigen::Matrix4d p =
          driver::is_projection_mistake(model.id)
              ? driver::projection_with_mistake(
                    model.id,
                    [](double fov, double aspect, double n, double f) {
                      return lecture_projection(fov, aspect, -n, -f, false);
                    },
                    a[0].get<double>(), a[1].get<double>(), near, far)
              : lecture_projection(a[0].get<double>(), a[1].get<double>(), positive ? near : -near,
                                   positive ? far : -far, !positive);
      if (model.id == "positive_near_far_z_scale") p.row(2) = -p.row(2);
      json value = json::array();
      if (f == "get_projection_matrix") {
        value = matrix_json(p);
      } else {
        for (const json& x : a[4]) {
          const Eigen::Vector4d c = p * Eigen::Vector4d(x[0].get<double>(), x[1].get<double>(), x[2].get<double>(), 1);
          value.push_back(json::array({c.x() / c.w(), c.y() / c.w(), c.z() / c.w()}));
        }
      }
      results.push_back(json{{"value", value}});
    }
    out.doc = json{{"kind", "call"}, {"results", results}};
    return out;
  }
  if (!expected.image) return std::nullopt;
  const image_data& e = *expected.image;
  if (model.id == "positive_near_far") {
    image_data img = e;
    for (int y = 0; y < e.height; ++y)
      for (int x = 0; x < e.width; ++x) {
        const size_t to = img.index(x, y), from = e.index(e.width - 1 - x, e.height - 1 - y);
        for (int c = 0; c < 3; ++c) img.color[to * 3 + c] = e.color[from * 3 + c];
        img.depth[to] = e.depth[from];
      }
    out.doc = expected.doc;
    out.image = std::move(img);
    return out;
  }
  if (model.id == "w_reciprocal_depth") {
    out.doc = expected.doc;
    out.image = one_depth_per_pixel_image(expected.screen_triangles, e.width, e.height, 1, model_depth::w_reciprocal);
    out.screen_triangles = expected.screen_triangles;
    return out;
  }
  if (model.id == "positive_near_far_z_scale") {  // everything clipped: a blank picture
    image_data img = e;
    std::fill(img.color.begin(), img.color.end(), 0.0f);
    std::fill(img.depth.begin(), img.depth.end(), std::numeric_limits<float>::infinity());
    out.doc = expected.doc;
    out.image = std::move(img);
    return out;
  }
  if (model.id == "msaa_black_edges" || model.id == "msaa_colour_times_coverage" ||
      model.id == "msaa_sample_index_overlap") {
    std::vector<screen_triangle> tris = expected.screen_triangles;
    std::string error;
    if (kind == "screen_triangles" && !parse_triangles(test.input["triangles"], tris, error)) return std::nullopt;
    const int samples = samples_per_pixel(test);
    out.doc = expected.doc;
    out.image = model.id == "msaa_black_edges" ? one_depth_per_pixel_image(tris, e.width, e.height, samples)
                : model.id == "msaa_colour_times_coverage"
                    ? colour_times_coverage_image(tris, e.width, e.height, samples)
                    : sample_index_overlap_image(tris, e.width, e.height, samples);
    out.screen_triangles = tris;
    return out;
  }
  return std::nullopt;
}

std::optional<mistake_model> nothing_drawn_mistake(const test_spec& t) {
  const bool draws_with_depth = (t.scene && t.scene->filled) || t.input.value("kind", "") == "screen_triangles";
  if (!draws_with_depth || !(has_task(t, "A2T2") || has_task(t, "A2T3"))) return std::nullopt;
  return mistake_model{"depth_never_passes", kDepthNeverPasses, nullptr};
}

}  // namespace grader
