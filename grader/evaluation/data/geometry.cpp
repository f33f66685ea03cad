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

coverage_map classify(const std::vector<screen_triangle>& triangles, int width, int height, int samples,
                      double ambiguous_distance, double depth_tie) {
  coverage_map m;
  m.width = width;
  m.height = height;
  m.samples = samples;
  const size_t pixels = size_t(width) * height;
  const std::vector<Eigen::Vector2d> offsets = sample_offsets(samples);
  const size_t n = pixels * offsets.size();
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> best(n, inf), second(n, inf);
  std::vector<int> best_tri(n, -1);
  std::vector<unsigned char> amb(n, 0);

  for (size_t ti = 0; ti < triangles.size(); ++ti) {
    const screen_triangle& t = triangles[ti];
    // Signed distances to the three edge lines, positive inside (for a non-degenerate triangle):
    // a sample more than the distance outside one line, or inside all three, is far from every
    // edge, and only the others need the distances to the edge segments.
    const double area = t.signed_area();
    double nx[3], ny[3], c0[3];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& a = t.v[k];
      const Eigen::Vector3d& b = t.v[(k + 1) % 3];
      const double len = (b - a).head<2>().norm();
      const double s = (area > 0 ? 1.0 : -1.0) / (len > 0 ? len : 1.0);
      nx[k] = -(b.y() - a.y()) * s;
      ny[k] = (b.x() - a.x()) * s;
      c0[k] = -(nx[k] * a.x() + ny[k] * a.y());
    }
    const bool proper = area != 0 && std::isfinite(area);
    const double pad = ambiguous_distance + 1;
    const double min_x = std::min({t.v[0].x(), t.v[1].x(), t.v[2].x()}) - pad;
    const double max_x = std::max({t.v[0].x(), t.v[1].x(), t.v[2].x()}) + pad;
    const double min_y = std::min({t.v[0].y(), t.v[1].y(), t.v[2].y()}) - pad;
    const double max_y = std::max({t.v[0].y(), t.v[1].y(), t.v[2].y()}) + pad;
    const int x0 = int(std::clamp(std::floor(min_x), 0.0, double(width))),
              x1 = int(std::clamp(std::ceil(max_x), 0.0, double(width)));
    const int y0 = int(std::clamp(std::floor(min_y), 0.0, double(height))),
              y1 = int(std::clamp(std::ceil(max_y), 0.0, double(height)));
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x)
        for (size_t s = 0; s < offsets.size(); ++s) {
          const double sx = x + offsets[s].x(), sy = y + offsets[s].y();
          const size_t i = (size_t(y) * width + x) * offsets.size() + s;
          if (!proper) {  // covers nothing; ambiguous near its segments
            if (t.edge_distance(sx, sy) <= ambiguous_distance) amb[i] = 1;
            continue;
          }
          const double d0 = nx[0] * sx + ny[0] * sy + c0[0], d1 = nx[1] * sx + ny[1] * sy + c0[1],
                       d2 = nx[2] * sx + ny[2] * sy + c0[2];
          if (d0 < -ambiguous_distance || d1 < -ambiguous_distance || d2 < -ambiguous_distance) continue;
          const bool far_inside = d0 > ambiguous_distance && d1 > ambiguous_distance && d2 > ambiguous_distance;
          if (!far_inside && t.edge_distance(sx, sy) <= ambiguous_distance) {
            amb[i] = 1;
            continue;
          }
          if (!(d0 > 0 && d1 > 0 && d2 > 0)) continue;
          const double d = t.depth_at(sx, sy);
          if (d < best[i]) {
            second[i] = best[i];
            best[i] = d;
            best_tri[i] = int(ti);
          } else if (d < second[i]) {
            second[i] = d;
          }
        }
  }

  m.ambiguous.assign(pixels, 0);
  m.covered.assign(pixels, 0);
  m.winner.assign(pixels, -1);
  m.color.assign(pixels, Eigen::Vector3f::Zero());
  m.depth.assign(pixels, std::numeric_limits<float>::infinity());
  for (size_t p = 0; p < pixels; ++p) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (size_t s = 0; s < offsets.size(); ++s) {
      const size_t i = p * offsets.size() + s;
      if (best_tri[i] >= 0 && second[i] - best[i] <= depth_tie) amb[i] = 1;
      if (amb[i]) m.ambiguous[p] = 1;
      if (best_tri[i] >= 0) {
        ++m.covered[p];
        sum += triangles[best_tri[i]].color;
      }
    }
    m.color[p] = (sum / double(offsets.size())).cast<float>();
    if (offsets.size() == 1 && best_tri[p] >= 0) {
      m.winner[p] = best_tri[p];
      m.depth[p] = float(best[p]);
    }
  }
  return m;
}

}  // namespace grader
