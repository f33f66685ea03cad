#pragma once

#include <Eigen/Core>
#include <vector>

// The course's A2 scene: two overlapping triangles at z = -2 (green, nearer) and z = -5 (blue),
// seen from (0, 0, 5) with get_projection_matrix(45, 1, 0.1, 50) on a 700 x 700 image.
namespace a2_scene {

constexpr int width = 700;
constexpr int height = 700;
inline const Eigen::Vector3f eye_pos{0, 0, 5};

inline const std::vector<Eigen::Vector3f> positions{
    {2, 0, -2}, {0, 2, -2}, {-2, 0, -2}, {3.5, -1, -5}, {2.5, 1.5, -5}, {-1, 0.5, -5}};
inline const std::vector<Eigen::Vector3i> indices{{0, 1, 2}, {3, 4, 5}};
inline const std::vector<Eigen::Vector3f> colors{{217.0, 238.0, 185.0}, {217.0, 238.0, 185.0}, {217.0, 238.0, 185.0},
                                                 {185.0, 217.0, 238.0}, {185.0, 217.0, 238.0}, {185.0, 217.0, 238.0}};

}  // namespace a2_scene
