#include "evaluation/data/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace grader {

namespace {

double cross(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double x, double y) {
  return (b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x());
}

bool number3(const nlohmann::json& j) {
  if (!j.is_array() || j.size() != 3) return false;
  for (const auto& x : j)
    if (!x.is_number() || !std::isfinite(x.get<double>())) return false;
  return true;
}

}  // namespace

double segment_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double x, double y) {
  const Eigen::Vector2d p(x, y), a2 = a.head<2>(), d = b.head<2>() - a2;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a2).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (a2 + t * d)).norm();
}

double screen_triangle::signed_area() const {
  return (v[1].x() - v[0].x()) * (v[2].y() - v[0].y()) - (v[2].x() - v[0].x()) * (v[1].y() - v[0].y());
}

double screen_triangle::depth_at(double x, double y) const {
  const double area = signed_area();
  if (area == 0) return std::numeric_limits<double>::quiet_NaN();
  const double alpha = cross(v[1], v[2], x, y) / area;
  const double beta = cross(v[2], v[0], x, y) / area;
  return alpha * v[0].z() + beta * v[1].z() + (1 - alpha - beta) * v[2].z();
}

bool screen_triangle::inside_top_left(double x, double y) const {
  const double area = signed_area();
  if (area == 0 || std::isnan(area)) return false;
  const double orientation = area > 0 ? 1.0 : -1.0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d &a = v[i], &b = v[(i + 1) % 3];
    const double dx = orientation * (b.x() - a.x()), dy = orientation * (b.y() - a.y());
    const double e = orientation * cross(a, b, x, y);
    if (e < 0) return false;
    if (e == 0 && !(dy < 0 || (dy == 0 && dx < 0))) return false;  // a tie on an edge neither top nor left
  }
  return true;
}

double screen_triangle::depth_w_reciprocal(double x, double y) const {
  const double area = signed_area();
  if (area == 0) return std::numeric_limits<double>::quiet_NaN();
  const double alpha = cross(v[1], v[2], x, y) / area;
  const double beta = cross(v[2], v[0], x, y) / area;
  const double gamma = 1 - alpha - beta;
  const double w_reciprocal = 1 / (alpha / w[0] + beta / w[1] + gamma / w[2]);
  return (alpha * v[0].z() / w[0] + beta * v[1].z() / w[1] + gamma * v[2].z() / w[2]) * w_reciprocal;
}

double screen_triangle::edge_distance(double x, double y) const {
  return std::min(
      {segment_distance(v[0], v[1], x, y), segment_distance(v[1], v[2], x, y), segment_distance(v[2], v[0], x, y)});
}

bool screen_triangle::inside(double x, double y) const {
  const double e0 = cross(v[0], v[1], x, y), e1 = cross(v[1], v[2], x, y), e2 = cross(v[2], v[0], x, y);
  return (e0 > 0 && e1 > 0 && e2 > 0) || (e0 < 0 && e1 < 0 && e2 < 0);
}

bool parse_triangles(const nlohmann::json& j, std::vector<screen_triangle>& out, std::string& error) {
  out.clear();
  if (!j.is_array()) {
    error = "expected a list of triangles";
    return false;
  }
  for (size_t i = 0; i < j.size(); ++i) {
    const auto& t = j[i];
    if (!t.is_object() || !t.contains("v") || !t.contains("color") || !t["v"].is_array() || t["v"].size() != 3 ||
        !number3(t["color"])) {
      error = "triangle " + std::to_string(i) + " is not {\"v\": [[x, y, z] x 3], \"color\": [r, g, b]}";
      return false;
    }
    screen_triangle s;
    for (int k = 0; k < 3; ++k) {
      if (!number3(t["v"][k])) {
        error = "triangle " + std::to_string(i) + " vertex " + std::to_string(k) + " is not [x, y, z]";
        return false;
      }
      for (int c = 0; c < 3; ++c) s.v[k][c] = t["v"][k][c].get<double>();
    }
    for (int c = 0; c < 3; ++c) s.color[c] = t["color"][c].get<double>();
    if (t.contains("w")) {
      if (!number3(t["w"])) {
        error = "triangle " + std::to_string(i) + " w is not [w0, w1, w2]";
        return false;
      }
      for (int k = 0; k < 3; ++k) s.w[k] = t["w"][k].get<double>();
    }
    out.push_back(s);
  }
  return true;
}

screen_triangle triangle_from_vertices(const nlohmann::json& v) {
  screen_triangle s;
  for (int k = 0; k < 3; ++k)
    for (int c = 0; c < 3; ++c) s.v[k][c] = v.at(k).at(c).get<double>();
  s.color = Eigen::Vector3d::Zero();
  return s;
}

std::vector<Eigen::Vector2d> sample_offsets(int samples) {
  if (samples == 4) return {{0.25, 0.25}, {0.75, 0.25}, {0.25, 0.75}, {0.75, 0.75}};
  return {{0.5, 0.5}};
}

namespace {

// Per sample, as the triangles are classified: the nearest depth and the second nearest, the
// nearest triangle, and whether the sample is ambiguous.
struct sample_depths {
  std::vector<double> best, second;
  std::vector<int> best_tri;
  std::vector<unsigned char> amb;

  explicit sample_depths(size_t n)
      : best(n, std::numeric_limits<double>::infinity()),
        second(n, std::numeric_limits<double>::infinity()),
        best_tri(n, -1),
        amb(n, 0) {}

  void cover(size_t i, double d, int triangle) {
    if (d < best[i]) {
      second[i] = best[i];
      best[i] = d;
      best_tri[i] = triangle;
    } else if (d < second[i]) {
      second[i] = d;
    }
  }
};

// Signed distances to the three edge lines, positive inside (for a non-degenerate triangle): a
// sample more than the distance outside one line, or inside all three, is far from every edge,
// and only the others need the distances to the edge segments.
struct edge_lines {
  double nx[3], ny[3], c0[3];

  edge_lines(const screen_triangle& t, double area) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& a = t.v[k];
      const Eigen::Vector3d& b = t.v[(k + 1) % 3];
      const double len = (b - a).head<2>().norm();
      const double s = (area > 0 ? 1.0 : -1.0) / (len > 0 ? len : 1.0);
      nx[k] = -(b.y() - a.y()) * s;
      ny[k] = (b.x() - a.x()) * s;
      c0[k] = -(nx[k] * a.x() + ny[k] * a.y());
    }
  }
  double distance(int k, double x, double y) const { return nx[k] * x + ny[k] * y + c0[k]; }
};

struct pixel_box {
  int x0, x1, y0, y1;  // [x0, x1) x [y0, y1)
};

// The pixels of the triangle's bounding box grown by pad, within the image.
pixel_box padded_box(const screen_triangle& t, double pad, int width, int height) {
  const double min_x = std::min({t.v[0].x(), t.v[1].x(), t.v[2].x()}) - pad;
  const double max_x = std::max({t.v[0].x(), t.v[1].x(), t.v[2].x()}) + pad;
  const double min_y = std::min({t.v[0].y(), t.v[1].y(), t.v[2].y()}) - pad;
  const double max_y = std::max({t.v[0].y(), t.v[1].y(), t.v[2].y()}) + pad;
  return {int(std::clamp(std::floor(min_x), 0.0, double(width))), int(std::clamp(std::ceil(max_x), 0.0, double(width))),
          int(std::clamp(std::floor(min_y), 0.0, double(height))),
          int(std::clamp(std::ceil(max_y), 0.0, double(height)))};
}

// One triangle's part: the samples near it that it covers (with their depth), or that are
// ambiguous (near one of its edges).
void classify_triangle(const screen_triangle& t, int ti, int width, int height,
                       const std::vector<Eigen::Vector2d>& offsets, double ambiguous_distance, sample_depths& samples) {
  const double area = t.signed_area();
  const edge_lines lines(t, area);
  const bool proper = area != 0 && std::isfinite(area);
  const pixel_box box = padded_box(t, ambiguous_distance + 1, width, height);
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x)
      for (size_t s = 0; s < offsets.size(); ++s) {
        const double sx = x + offsets[s].x(), sy = y + offsets[s].y();
        const size_t i = (size_t(y) * width + x) * offsets.size() + s;
        if (!proper) {  // covers nothing; ambiguous near its segments
          if (t.edge_distance(sx, sy) <= ambiguous_distance) samples.amb[i] = 1;
          continue;
        }
        const double d0 = lines.distance(0, sx, sy), d1 = lines.distance(1, sx, sy), d2 = lines.distance(2, sx, sy);
        if (d0 < -ambiguous_distance || d1 < -ambiguous_distance || d2 < -ambiguous_distance) continue;
        const bool far_inside = d0 > ambiguous_distance && d1 > ambiguous_distance && d2 > ambiguous_distance;
        if (!far_inside && t.edge_distance(sx, sy) <= ambiguous_distance) {
          samples.amb[i] = 1;
          continue;
        }
        if (!(d0 > 0 && d1 > 0 && d2 > 0)) continue;
        samples.cover(i, t.depth_at(sx, sy), ti);
      }
}

// The samples' classes gathered per pixel (a depth tie is ambiguous too).
void fill_pixels(coverage_map& m, const std::vector<screen_triangle>& triangles, size_t samples_per_pixel,
                 sample_depths& samples, double depth_tie) {
  const size_t pixels = size_t(m.width) * m.height;
  m.ambiguous.assign(pixels, 0);
  m.covered.assign(pixels, 0);
  m.winner.assign(pixels, -1);
  m.color.assign(pixels, Eigen::Vector3f::Zero());
  m.depth.assign(pixels, std::numeric_limits<float>::infinity());
  for (size_t p = 0; p < pixels; ++p) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (size_t s = 0; s < samples_per_pixel; ++s) {
      const size_t i = p * samples_per_pixel + s;
      if (samples.best_tri[i] >= 0 && samples.second[i] - samples.best[i] <= depth_tie) samples.amb[i] = 1;
      if (samples.amb[i]) m.ambiguous[p] = 1;
      if (samples.best_tri[i] >= 0) {
        ++m.covered[p];
        sum += triangles[samples.best_tri[i]].color;
      }
    }
    m.color[p] = (sum / double(samples_per_pixel)).cast<float>();
    if (samples_per_pixel == 1 && samples.best_tri[p] >= 0) {
      m.winner[p] = samples.best_tri[p];
      m.depth[p] = float(samples.best[p]);
    }
  }
}

}  // namespace

coverage_map classify(const std::vector<screen_triangle>& triangles, int width, int height, int samples,
                      double ambiguous_distance, double depth_tie) {
  coverage_map m;
  m.width = width;
  m.height = height;
  m.samples = samples;
  const std::vector<Eigen::Vector2d> offsets = sample_offsets(samples);
  sample_depths depths(size_t(width) * height * offsets.size());
  for (size_t ti = 0; ti < triangles.size(); ++ti)
    classify_triangle(triangles[ti], int(ti), width, height, offsets, ambiguous_distance, depths);
  fill_pixels(m, triangles, offsets.size(), depths, depth_tie);
  return m;
}

}  // namespace grader
