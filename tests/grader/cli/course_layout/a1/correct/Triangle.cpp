#include "Triangle.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

Triangle::Triangle() {
    for (int i = 0; i < 3; ++i) {
        v[i] << 0, 0, 0;
        color[i] << 0, 0, 0;
        tex_coords[i] << 0, 0;
    }
}

void Triangle::setVertex(int ind, Vector3f ver) { v[ind] = ver; }

void Triangle::setNormal(int ind, Vector3f n) { normal[ind] = n; }

void Triangle::setColor(int ind, float r, float g, float b) {
    if ((r < 0.0) || (r > 255.) || (g < 0.0) || (g > 255.) || (b < 0.0) || (b > 255.)) {
        throw std::runtime_error("Invalid color values");
    }
    color[ind] = Vector3f((float)r / 255., (float)g / 255., (float)b / 255.);
}

void Triangle::setTexCoord(int ind, float s, float t) { tex_coords[ind] = Vector2f(s, t); }

std::array<Vector4f, 3> Triangle::toVector4() const {
    std::array<Vector4f, 3> res;
    std::transform(std::begin(v), std::end(v), res.begin(), [](auto& vec) { return Vector4f(vec.x(), vec.y(), vec.z(), 1.f); });
    return res;
}
