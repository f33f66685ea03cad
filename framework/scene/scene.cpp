#include "scene.h"

#include <Eigen/Geometry>

namespace rst {

Eigen::Matrix4f model_matrix(const transform& t) {
  Eigen::Affine3f m = Eigen::Affine3f::Identity();
  m.translate(t.translate);
  if (t.rotate_degrees != 0)
    m.rotate(Eigen::AngleAxisf(t.rotate_degrees * float(EIGEN_PI) / 180.0f, t.rotate_axis.normalized()));
  m.scale(t.scale);
  return m.matrix();
}

const std::vector<std::string>& visibility_names() {
  static const std::vector<std::string> names{"none", "painter", "depth_test"};
  return names;
}
const std::vector<std::string>& shading_names() {
  static const std::vector<std::string> names{"none", "flat", "gouraud", "phong"};
  return names;
}
const std::vector<std::string>& lighting_names() {
  static const std::vector<std::string> names{"none", "blinn_phong"};
  return names;
}
const std::vector<std::string>& texture_filter_names() {
  static const std::vector<std::string> names{"none", "nearest", "bilinear", "trilinear"};
  return names;
}
const std::vector<int>& msaa_values() {
  static const std::vector<int> values{1, 2, 4, 8, 16};
  return values;
}

}  // namespace rst
