#include "scene_warnings.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>

#include "camera_matrices.h"
#include "clip.h"
#include "exact_raster.h"
#include "viewport.h"

namespace rst {

namespace {

std::string object_label(const scene& s, size_t i) {
  const std::string path = "objects[" + std::to_string(i) + "]";
  return s.objects[i].name.empty() || s.objects[i].name == path ? path : path + " (\"" + s.objects[i].name + "\")";
}

Eigen::Matrix4f view_projection(const scene& s) {
  return projection_matrix(s.camera, float(s.width) / float(s.height)) * view_matrix(s.camera);
}

// Triangles of each object with a vertex behind the near plane.
std::vector<size_t> triangles_behind_near_plane(const scene& s) {
  const Eigen::Matrix4f vp = view_projection(s);
  std::vector<size_t> behind(s.objects.size(), 0);
  for (size_t i = 0; i < s.objects.size(); ++i) {
    const object& o = s.objects[i];
    const Eigen::Matrix4f mvp = vp * model_matrix(o.transform);
    for (const Eigen::Vector3i& t : o.mesh.indices)
      for (int k = 0; k < 3; ++k)
        if (near_distance(mvp * o.mesh.positions[t[k]].homogeneous()) < 0) {
          ++behind[i];
          break;
        }
  }
  return behind;
}

// Pixels covered by more than one triangle (one sample at the centre, clipped at the near
// plane), and the first such pixel with the objects of its two triangles.
struct overlap {
  size_t pixels = 0;
  int x = 0, y = 0;
  size_t first_object = 0, second_object = 0;
};

overlap find_overlap(const scene& s) {
  const Eigen::Matrix4f vp = view_projection(s);
  std::vector<int64_t> owner(size_t(s.width) * size_t(s.height), -1);  // triangle id, -1: none yet
  std::vector<uint8_t> counted(owner.size(), 0);
  std::vector<size_t> object_of;  // triangle id -> object
  overlap result;
  for (size_t i = 0; i < s.objects.size(); ++i) {
    const object& o = s.objects[i];
    const Eigen::Matrix4f mvp = vp * model_matrix(o.transform);
    for (const Eigen::Vector3i& t : o.mesh.indices) {
      std::vector<clip_vertex> polygon(3);
      for (int k = 0; k < 3; ++k) polygon[k].position = mvp * o.mesh.positions[t[k]].homogeneous();
      polygon = clip_polygon(polygon);
      const int64_t id = int64_t(object_of.size());
      object_of.push_back(i);
      for (size_t k = 2; k < polygon.size(); ++k) {
        Eigen::Vector2d screen[3];
        const clip_vertex* corner[3] = {&polygon[0], &polygon[k - 1], &polygon[k]};
        for (int j = 0; j < 3; ++j)
          screen[j] = viewport(corner[j]->position.head<3>() / corner[j]->position.w(), s.width, s.height)
                          .head<2>()
                          .cast<double>();
        if (!(screen[0].allFinite() && screen[1].allFinite() && screen[2].allFinite())) continue;
        // The parts of one clipped polygon share edges: the rule covers each centre once.
        for_each_covered_pixel(exact_triangle(screen[0], screen[1], screen[2]), s.width, s.height, [&](int x, int y) {
          const size_t p = size_t(y) * size_t(s.width) + size_t(x);
          if (owner[p] < 0 || owner[p] == id) {
            owner[p] = id;
            return;
          }
          if (counted[p]) return;
          counted[p] = 1;
          if (result.pixels++ == 0) result.x = x, result.y = y, result.first_object = object_of[size_t(owner[p])],
                                    result.second_object = i;
        });
      }
    }
  }
  return result;
}

template <class T>
std::string name_of(const std::vector<std::string>& names, T value) {
  return names[size_t(value)];
}

}  // namespace

std::string to_string(const scene_message& m) {
  return (m.kind == scene_message::level::warning ? "warning: " : "note: ") + m.text;
}

std::vector<scene_message> check_scene(const scene& s) { return check_scene(s, s.effects); }

std::vector<scene_message> check_scene(const scene& s, const effects& called_for) {
  std::vector<scene_message> out;
  auto warn = [&](std::string text) { out.push_back({scene_message::level::warning, std::move(text)}); };
  auto note = [&](std::string text) { out.push_back({scene_message::level::note, std::move(text)}); };
  const effects& e = s.effects;
  const bool lit = e.lighting == lighting::blinn_phong;

  if (!e.wireframe && e.visibility != visibility::depth_test) {
    const overlap o = find_overlap(s);
    if (o.pixels > 0) {
      const std::string where = std::to_string(o.pixels) + " pixels are covered by more than one triangle, e.g. (" +
                                std::to_string(o.x) + ", " + std::to_string(o.y) + ") by " +
                                object_label(s, o.first_object) +
                                (o.first_object == o.second_object ? " twice" : " and " + object_label(s, o.second_object));
      if (e.visibility == visibility::none)
        warn("effects.visibility: " + where + ", and the scene does not call for depth_test: the draw order decides what is in front");
      else
        warn("effects.visibility: " + where + "; the painter's order (back to front by mean depth) is wrong where "
             "overlaps form a cycle or triangles intersect: depth_test is right for every sample");
    }
  }

  const std::vector<size_t> behind = triangles_behind_near_plane(s);
  size_t behind_total = 0;
  for (size_t i = 0; i < behind.size(); ++i) {
    behind_total += behind[i];
    if (behind[i] > 0 && !e.clipping)
      warn("effects.clipping: " + std::to_string(behind[i]) + " triangles of " + object_label(s, i) +
           " reach behind the near plane (w <= near) and the scene does not call for clipping: they are divided by "
           "a w of the wrong sign");
  }
  if (e.clipping && called_for.clipping && behind_total == 0)
    note("effects.clipping: no triangle reaches behind the near plane: nothing to clip");

  bool any_texture = false;
  for (size_t i = 0; i < s.objects.size(); ++i) {
    const object& o = s.objects[i];
    if (!o.texture) continue;
    any_texture = true;
    if (e.texture == texture_filter::none)
      warn("effects.texture: " + object_label(s, i) +
           " has a texture and the scene does not call for a texture filter (nearest or bilinear): it is drawn untextured");
    else if (o.mesh.uvs.empty())
      warn("effects.texture: " + object_label(s, i) +
           " has a texture but no texture coordinates (uvs): it is drawn untextured");
  }
  if (e.texture != texture_filter::none && !any_texture)
    note("effects.texture: " + name_of(texture_filter_names(), e.texture) + " is called for and no object has a texture");

  if (e.wireframe) {
    std::vector<std::string> unused;
    if (e.visibility != visibility::none) unused.push_back("visibility");
    if (e.msaa > 1) unused.push_back("msaa");
    if (e.shading != shading::none) unused.push_back("shading");
    if (lit) unused.push_back("lighting");
    if (e.texture != texture_filter::none) unused.push_back("texture");
    for (const std::string& u : unused)
      note("effects." + u + ": not used by a wireframe (edges as one-pixel lines in the triangles' colours)");
    return out;
  }
  if (lit && e.shading == shading::none)
    note("effects.lighting: blinn_phong needs a shading that evaluates it (flat, gouraud or phong); with shading none it is not used");
  if (!lit && (e.shading == shading::gouraud || e.shading == shading::phong))
    note("effects.shading: " + name_of(shading_names(), e.shading) +
         " without lighting interpolates the vertex colours, as shading none does");
  if (lit && e.shading != shading::none) {
    if (s.lights.empty()) note("effects.lighting: the scene has no lights: only the ambient term lights it");
    if (e.shading != shading::flat)
      for (size_t i = 0; i < s.objects.size(); ++i)
        if (s.objects[i].mesh.normals.empty())
          note("effects.shading: " + object_label(s, i) + " has no normals: " + name_of(shading_names(), e.shading) +
               " shading uses its face normals");
  }
  return out;
}

std::vector<std::string> ignored_effects(const effects& wanted, const effects& drawn) {
  const effects defaults;
  std::vector<std::string> out;
  auto check = [&](const std::string& field, bool called_for, bool same, const std::string& want, const std::string& got) {
    if (called_for && !same) out.push_back("effects." + field + ": " + want + " is not drawn (drawn: " + got + ")");
  };
  auto yes_no = [](bool b) { return std::string(b ? "true" : "false"); };
  check("visibility", wanted.visibility != defaults.visibility, wanted.visibility == drawn.visibility,
        name_of(visibility_names(), wanted.visibility), name_of(visibility_names(), drawn.visibility));
  check("msaa", wanted.msaa != defaults.msaa, wanted.msaa == drawn.msaa, std::to_string(wanted.msaa),
        std::to_string(drawn.msaa));
  check("clipping", wanted.clipping != defaults.clipping, wanted.clipping == drawn.clipping, yes_no(wanted.clipping),
        yes_no(drawn.clipping));
  check("wireframe", wanted.wireframe != defaults.wireframe, wanted.wireframe == drawn.wireframe,
        yes_no(wanted.wireframe), yes_no(drawn.wireframe));
  check("shading", wanted.shading != defaults.shading, wanted.shading == drawn.shading,
        name_of(shading_names(), wanted.shading), name_of(shading_names(), drawn.shading));
  check("lighting", wanted.lighting != defaults.lighting, wanted.lighting == drawn.lighting,
        name_of(lighting_names(), wanted.lighting), name_of(lighting_names(), drawn.lighting));
  check("texture", wanted.texture != defaults.texture, wanted.texture == drawn.texture,
        name_of(texture_filter_names(), wanted.texture), name_of(texture_filter_names(), drawn.texture));
  return out;
}

}  // namespace rst
