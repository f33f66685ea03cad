// Broken scene files: each error names the file, the JSON path of the field and what was expected.
#include <catch2/catch.hpp>

#include "scene_loader.h"
#include "scene_test_files.h"

namespace {

// The message parse_scene throws for this text (fails the test when it does not throw).
std::string error_of(const std::string& text, const std::string& file = "broken.json") {
  try {
    rst::parse_scene(text, file);
  } catch (const rst::scene_error& e) {
    return e.what();
  }
  FAIL("no error for " << text);
  return "";
}

const std::string triangle = R"("triangles": {"positions": [[0,0,0],[1,0,0],[0,1,0]]})";

}  // namespace

TEST_CASE("broken scenes name the file, the field and what was expected", "[scene]") {
  struct broken {
    std::string text, path, expected;
  };
  const std::vector<broken> cases{
      {R"({"width": "700", "objects": []})", "broken.json: width:", "expected an integer"},
      {R"({"width": 0, "objects": []})", "broken.json: width:", "expected an integer from 1"},
      {R"({"camera": {}})", "broken.json: objects: missing", "an array of objects"},
      {R"({"objects": [{"triangles": {"indices": [[0,1,2]]}}]})", "broken.json: objects[0].triangles.positions: missing",
       "[x, y, z]"},
      {R"({"objects": [{"triangles": {"positions": [[0,0,0],[1,0,"x"],[0,1,0]]}}]})",
       "broken.json: objects[0].triangles.positions[1][2]:", "expected a number, got \"x\""},
      {R"({"objects": [{)" + triangle + R"(, "transform": {"rotate": {"axis": [0, 1], "degrees": 30}}}]})",
       "broken.json: objects[0].transform.rotate.axis:", "expected an array of 3 numbers"},
      {R"({"objects": [{)" + triangle + R"(, "transform": {"rotate": {"axis": [0, 0, 1]}}}]})",
       "broken.json: objects[0].transform.rotate.degrees: missing", "the angle in degrees"},
      {R"({"objects": [{)" + triangle + R"(, "transform": {"scael": 2}}]})", "broken.json: objects[0].transform.scael:",
       "unknown key; known keys here: translate, rotate, scale"},
      {R"({"objects": [], "effect": {}})", "broken.json: effect:", "known keys here: width, height, camera, objects"},
      {R"({"objects": [], "effects": {"visibility": "zbuffer"}})", "broken.json: effects.visibility:",
       "expected one of none, painter, depth_test, got \"zbuffer\""},
      {R"({"objects": [], "effects": {"msaa": 3}})", "broken.json: effects.msaa:", "expected one of 1, 2, 4, 8, 16, got 3"},
      {R"({"objects": [], "effects": {"msaa": 4294967300}})", "broken.json: effects.msaa:", "got 4294967300"},
      {R"({"objects": [], "effects": {"shading": "smooth"}})", "broken.json: effects.shading:",
       "one of none, flat, gouraud, phong"},
      {R"({"objects": [], "effects": {"clipping": 1}})", "broken.json: effects.clipping:", "expected true or false"},
      {R"({"objects": [], "camera": {"near": 1e39}})", "broken.json: camera.near:", "expected a finite number"},
      {R"({"objects": [], "camera": {"near": 10, "far": 5}})", "broken.json: camera:", "expected far > near"},
      {R"({"objects": [{)" + triangle + R"(, "color": [300, 0, 0]}]})", "broken.json: objects[0].color:",
       "three numbers in 0..255"},
      {R"({"objects": [{"triangles": {"positions": [[0,0,0],[1,0,0],[0,1,0]], "indices": [[0,1,3]]}}]})",
       "broken.json: objects[0].triangles.indices[0][2]:", "a vertex index below 3"},
      {R"({"objects": [{"mesh": {"shape": "cone"}}]})", "broken.json: objects[0].mesh.shape:",
       "one of plane, grid, cube, uv_sphere, torus"},
      {R"({"objects": [{"mesh": {"shape": "uv_sphere", "rings": 1}}]})", "broken.json: objects[0].mesh.rings:",
       "an integer from 2"},
      {R"({"objects": [{"mesh": {"shape": "cube", "radius": 1}}]})", "broken.json: objects[0].mesh.radius:",
       "unknown key; known keys here: shape, size"},
      {R"({"objects": [{"mesh": {"shape": "cube"}, "obj": "x.obj"}]})", "broken.json: objects[0]:",
       "exactly one of \"triangles\", \"obj\" or \"mesh\", got 2"},
      {R"({"objects": [{"obj": "missing.obj"}]})", "broken.json: objects[0].obj:", "the OBJ file missing.obj does not exist"},
      {R"({"objects": [{)" + triangle + R"(, "texture": "missing.png"}]})", "broken.json: objects[0].texture:",
       "the texture file missing.png does not exist"},
  };
  for (const broken& b : cases) {
    INFO(b.text);
    const std::string message = error_of(b.text);
    CHECK_THAT(message, Catch::Contains(b.path) && Catch::Contains(b.expected));
  }
}

TEST_CASE("NaN, Infinity and numbers beyond a double are not JSON: the parse error names the file", "[scene]") {
  CHECK_THAT(error_of(R"({"objects": [], "width": NaN})"), Catch::StartsWith("broken.json: not valid JSON"));
  CHECK_THAT(error_of(R"({"objects": [], "camera": {"near": Infinity}})"), Catch::StartsWith("broken.json: not valid JSON"));
  CHECK_THAT(error_of(R"({"objects": [], "camera": {"near": 1e999}})"),
             Catch::StartsWith("broken.json: not valid JSON") && Catch::Contains("1e999"));
}

TEST_CASE("a missing scene file and a broken OBJ file are named", "[scene]") {
  CHECK_THROWS_WITH(rst::load_scene("/nonexistent/s.json"), Catch::Contains("/nonexistent/s.json"));
  scratch_folder folder("broken_obj");
  folder.write("empty.obj", "# no faces\n");
  const std::string file = folder.write("s.json", R"({"objects": [{"obj": "empty.obj"}]})");
  CHECK_THROWS_WITH(rst::load_scene(file), Catch::Contains(file + ": objects[0].obj:") && Catch::Contains("empty.obj") &&
                                               Catch::Contains("holds no triangle"));
}
