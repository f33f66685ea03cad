#include <Eigen/Geometry>

#include "a1.h"

// A1T1 with Eigen's AngleAxisf in float, through an Affine3f.
Eigen::Matrix4f get_model_matrix(float rotation_angle) {
  Eigen::Affine3f model(Eigen::AngleAxisf(rotation_angle * float(EIGEN_PI) / 180.0f, Eigen::Vector3f::UnitZ()));
  return model.matrix();
}
