#pragma once

// Assignment 2: triangles and the z-buffer. Declarations of the task files; the contract of each
// function is written above its stub. rasterize_triangle (A2T2) and rasterize_triangle_msaa
// (A2T3) are members of rst::rasterizer (framework/course/rasterizer.h).

#include <Eigen/Dense>

// A2T1 (inside_triangle.cpp)
bool insideTriangle(float x, float y, const Eigen::Vector3f* v);
