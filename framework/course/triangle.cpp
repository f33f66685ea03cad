#include "triangle.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace {

void check_index(int ind, const char* setter) {
  if (ind < 0 || ind > 2)
    throw std::invalid_argument(fmt::format("Triangle::{}: vertex index {} is not 0, 1 or 2", setter, ind));
}

template <typename Vec>
void check_finite(const Vec& value, int ind, const char* setter) {
  if (!value.allFinite())
    throw std::invalid_argument(fmt::format("Triangle::{}: vertex {} has a NaN or infinite component", setter, ind));
}

}  // namespace

Triangle::Triangle() {
  for (int i = 0; i < 3; ++i) {
    v[i] = Eigen::Vector3f::Zero();
    w[i] = 1.0f;
    color[i] = Eigen::Vector3f::Zero();
    tex_coords[i] = Eigen::Vector2f::Zero();
    normal[i] = Eigen::Vector3f::Zero();
    view_pos[i] = Eigen::Vector3f::Zero();
  }
}

void Triangle::setVertex(int ind, const Eigen::Vector3f& ver) {
  check_index(ind, "setVertex");
  check_finite(ver, ind, "setVertex");
  v[ind] = ver;
}

void Triangle::setW(int ind, float clip_w) {
  check_index(ind, "setW");
  if (!std::isfinite(clip_w) || clip_w == 0.0f)
    throw std::invalid_argument(fmt::format("Triangle::setW: vertex {} has w = {} (must be finite and non-zero)", ind, clip_w));
  w[ind] = clip_w;
}

void Triangle::setNormal(int ind, const Eigen::Vector3f& n) {
  check_index(ind, "setNormal");
  check_finite(n, ind, "setNormal");
  normal[ind] = n;
}

void Triangle::setColor(int ind, float r, float g, float b) {
  check_index(ind, "setColor");
  for (float c : {r, g, b})
    if (!(c >= 0.0f && c <= 255.0f))
      throw std::invalid_argument(fmt::format(
          "Triangle::setColor: vertex {} colour ({}, {}, {}) is outside 0..255", ind, r, g, b));
  color[ind] = Eigen::Vector3f(r, g, b) / 255.0f;
}

void Triangle::setTexCoord(int ind, float s, float t) {
  check_index(ind, "setTexCoord");
  check_finite(Eigen::Vector2f(s, t), ind, "setTexCoord");
  tex_coords[ind] = Eigen::Vector2f(s, t);
}

void Triangle::setViewPosition(int ind, const Eigen::Vector3f& p) {
  check_index(ind, "setViewPosition");
  check_finite(p, ind, "setViewPosition");
  view_pos[ind] = p;
}

std::array<Eigen::Vector4f, 3> Triangle::toVector4() const {
  std::array<Eigen::Vector4f, 3> out;
  for (int i = 0; i < 3; ++i) out[i] = Eigen::Vector4f(v[i].x(), v[i].y(), v[i].z(), w[i]);
  return out;
}
