#pragma once

// Assignment 1: transformations and projection. Declarations of the task files; the contract of
// each function is written above its stub, in the file named after it.

#include <Eigen/Dense>

// A1T1 (model_matrix.cpp)
Eigen::Matrix4f get_model_matrix(float rotation_angle);
// A1T2 (projection_matrix.cpp)
Eigen::Matrix4f get_projection_matrix(float eye_fov, float aspect_ratio, float zNear, float zFar);
// A1T3, bonus (rotation.cpp)
Eigen::Matrix4f get_rotation(Eigen::Vector3f axis, float angle);
// A1T4, optional (view_matrix.cpp)
Eigen::Matrix4f get_view_matrix(Eigen::Vector3f eye, Eigen::Vector3f gaze, Eigen::Vector3f up);
