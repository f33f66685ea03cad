#pragma once

// Assignment 0: the Eigen warm-up. Declarations of the task files; the contract of each function
// is written above its stub, in the file named in the comment. Angles of rotations are in
// DEGREES, counter-clockwise; the angle between two vectors is returned in RADIANS.

#include <Eigen/Dense>
#include <vector>

// A0T1 (warmup.cpp): rotate a homogeneous 2D point about the origin, then translate it.
Eigen::Vector3f rotate_then_translate(const Eigen::Vector3f& p, float angle, float tx, float ty);

// A0T2 (vectors.cpp): vector basics.
float dot_product(const Eigen::Vector3f& a, const Eigen::Vector3f& b);
float angle_between(const Eigen::Vector3f& a, const Eigen::Vector3f& b);
Eigen::Vector3f project_onto(const Eigen::Vector3f& b, const Eigen::Vector3f& a);
Eigen::Vector3f cross_product(const Eigen::Vector3f& a, const Eigen::Vector3f& b);

// A0T3 (point_in_triangle.cpp): is p strictly inside the triangle a, b, c?
bool point_in_triangle(const Eigen::Vector2f& p, const Eigen::Vector2f& a, const Eigen::Vector2f& b,
                       const Eigen::Vector2f& c);

// A0T4 (linear_2d.cpp): linear maps of the plane as 3x3 homogeneous matrices.
Eigen::Matrix3f scale_2d(float sx, float sy);
Eigen::Matrix3f reflect_about_x_axis_2d();
Eigen::Matrix3f reflect_about_y_axis_2d();
Eigen::Matrix3f shear_x_2d(float a);
Eigen::Matrix3f rotate_2d(float angle);

// A0T5 (affine_2d.cpp): translation and rotation about a point.
Eigen::Matrix3f translate_2d(float tx, float ty);
Eigen::Matrix3f rotate_about_2d(const Eigen::Vector2f& c, float angle);

// A0T6 (convolve_1d.cpp): 1D discrete convolution, same length as the signal, clamp-to-edge.
std::vector<float> convolve_1d(const std::vector<float>& signal, const std::vector<float>& kernel);

// A0T7 (box_filter.cpp): 3x3 box filter of a single-channel image, clamp-to-edge.
std::vector<float> box_filter_3x3(const std::vector<float>& image, int width, int height);
