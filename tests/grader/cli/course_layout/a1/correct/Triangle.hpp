// A course-layout fixture written for the grader's tests from the GAMES101 skeleton's API names
// (docs/instructors/course_layout.md): a triangle as the course's A1 has it.
#ifndef RASTERIZER_TRIANGLE_H
#define RASTERIZER_TRIANGLE_H

#include <eigen3/Eigen/Eigen>

using namespace Eigen;

class Triangle {
public:
    Vector3f v[3];  // the vertices, counter-clockwise
    Vector3f color[3];
    Vector2f tex_coords[3];
    Vector3f normal[3];

    Triangle();

    Eigen::Vector3f a() const { return v[0]; }
    Eigen::Vector3f b() const { return v[1]; }
    Eigen::Vector3f c() const { return v[2]; }

    void setVertex(int ind, Vector3f ver);
    void setNormal(int ind, Vector3f n);
    void setColor(int ind, float r, float g, float b);
    Vector3f getColor() const { return color[0] * 255; }
    void setTexCoord(int ind, float s, float t);
    std::array<Vector4f, 3> toVector4() const;
};

#endif // RASTERIZER_TRIANGLE_H
