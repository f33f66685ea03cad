// Linked into apps whose assignments do not fill triangles (A0, A1): they draw wireframes only.
#include <stdexcept>

#include "rasterizer.h"

void rst::rasterizer::rasterize_triangle(const Triangle&) {
  throw std::logic_error("filled triangles are drawn by A2T2 rasterize_triangle, which this app does not link; "
                         "draw with rst::Primitive::Line");
}

void rst::rasterizer::rasterize_triangle_msaa(const Triangle&) {
  throw std::logic_error("anti-aliased triangles are drawn by A2T3 rasterize_triangle_msaa, which this app does not link");
}
