#include "shader.h"

Eigen::Vector3f normal_fragment_shader(const fragment_shader_payload& payload) {
  return (payload.normal.normalized() + Eigen::Vector3f(1, 1, 1)) / 2.0f * 255.0f;
}

Eigen::Vector3f vertex_shader(const vertex_shader_payload& payload) { return payload.position; }
