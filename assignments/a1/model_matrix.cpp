#include "a1.h"

// A1T1: get_model_matrix
//
// Returns the 4x4 model matrix that rotates a point by rotation_angle DEGREES about the z axis,
// counter-clockwise when seen from +z looking down at the origin (the lecture's R_z):
//
//     | cos a  -sin a  0  0 |
//     | sin a   cos a  0  0 |
//     |   0       0    1  0 |
//     |   0       0    0  1 |
//
// Rules: the angle is in degrees (convert to radians for std::cos / std::sin); any angle,
// including negative ones and ones beyond 360, is valid.
Eigen::Matrix4f get_model_matrix(float rotation_angle) {
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  // TODO A1T1: build the rotation about z.
  return model;
}
