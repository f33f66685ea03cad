#include "clip.h"

namespace rst {

clip_vertex lerp(const clip_vertex& a, const clip_vertex& b, float t) {
  clip_vertex r;
  r.position = a.position + t * (b.position - a.position);
  r.color = a.color + t * (b.color - a.color);
  r.normal = a.normal + t * (b.normal - a.normal);
  r.tex_coords = a.tex_coords + t * (b.tex_coords - a.tex_coords);
  r.view_pos = a.view_pos + t * (b.view_pos - a.view_pos);
  return r;
}

float near_distance(const Eigen::Vector4f& clip) { return clip.z() - clip.w(); }

namespace {

template <typename Distance>
std::vector<clip_vertex> clip_against(const std::vector<clip_vertex>& in, Distance distance) {
  std::vector<clip_vertex> out;
  const size_t n = in.size();
  for (size_t i = 0; i < n; ++i) {
    const clip_vertex& a = in[i];
    const clip_vertex& b = in[(i + 1) % n];
    const float da = distance(a.position);
    const float db = distance(b.position);
    if (da >= 0) out.push_back(a);
    // The edge crosses the plane: the intersection is computed from the inside end so that the
    // same edge shared by two triangles yields the same vertex in both.
    if ((da >= 0) != (db >= 0)) {
      if (da >= 0)
        out.push_back(lerp(a, b, da / (da - db)));
      else
        out.push_back(lerp(b, a, db / (db - da)));
    }
  }
  return out;
}

}  // namespace

std::vector<clip_vertex> clip_polygon(const std::vector<clip_vertex>& polygon) {
  std::vector<clip_vertex> result = clip_against(polygon, near_distance);
  if (result.size() < 3) result.clear();
  return result;
}

}  // namespace rst
