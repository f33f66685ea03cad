// effects_bench [--runs N] [--write FILE]: renders the bundled scenes with the scene pipeline,
// adding effects one at a time, and prints what each frame costs: time per frame (the median of N
// renders in this process, after one warm-up render, in the thread's CPU time) and the bytes of the buffers the frame
// allocated (the pipeline's counters). With --write FILE (docs/students/effects.md) the same table
// replaces the part of FILE between the markers below, or is appended when they are missing.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <ctime>
#include <memory>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "effects_pipeline.h"
#include "scene_loader.h"

namespace {

const char* const begin_marker = "<!-- effects_bench: begin -->";
const char* const end_marker = "<!-- effects_bench: end -->";

// One row: a scene with effects, and what its frame cost.
struct step {
  std::string label;
  std::function<void(rst::effects&)> add;  // the effect this row adds to the previous row's
};

struct ladder {
  std::string scene_file;
  std::vector<step> steps;  // from no effects (the first row) to the scene's own and beyond
};

std::vector<ladder> ladders() {
  using rst::effects;
  const step none{"no effects", [](effects& e) { e = effects{}; }};
  const step depth{"+ depth_test", [](effects& e) { e.visibility = rst::visibility::depth_test; }};
  const step clip{"+ clipping (nothing behind the near plane)", [](effects& e) { e.clipping = true; }};
  const step msaa4{"+ msaa 4", [](effects& e) { e.msaa = 4; }};
  const step flat{"+ shading flat, lighting blinn_phong", [](effects& e) {
                    e.shading = rst::shading::flat;
                    e.lighting = rst::lighting::blinn_phong;
                  }};
  const step gouraud{"shading flat -> gouraud", [](effects& e) { e.shading = rst::shading::gouraud; }};
  const step phong{"shading gouraud -> phong", [](effects& e) { e.shading = rst::shading::phong; }};
  const step texture{"+ texture bilinear (no object has a texture)",
                     [](effects& e) { e.texture = rst::texture_filter::bilinear; }};
  const step painter{"+ painter", [](effects& e) { e.visibility = rst::visibility::painter; }};
  const step painter_to_depth{"painter -> depth_test", [](effects& e) { e.visibility = rst::visibility::depth_test; }};
  // The same effects as the row above, measured again: the noise of the measurement.
  const step again{"(the row above again: noise)", [](effects&) {}};
  return {
      {"a2_two_triangles.json", {none, again, depth, clip, msaa4, texture}},
      {"painter_cycle.json", {none, painter, painter_to_depth}},
      {"lit_sphere_phong.json", {none, again, depth, clip, flat, gouraud, phong, msaa4, texture}},
      {"lit_torus.json", {none, again, depth, clip, flat, gouraud, phong, msaa4, texture}},
  };
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// CPU time of this thread, in milliseconds: on a shared machine, time spent waiting for a core
// is not the frame's.
double thread_cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

struct measured {
  double ms = 0;
  rst::pipeline_counters counters;
};

// The rows of one ladder, measured in rounds (each round renders every row once) so that a change
// of the machine's load falls on every row alike.
std::vector<measured> measure(const std::vector<rst::scene>& rows, int runs) {
  std::vector<std::unique_ptr<rst::scene_renderer>> renderers;
  std::vector<measured> out(rows.size());
  std::vector<std::vector<double>> times(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    renderers.push_back(std::make_unique<rst::scene_renderer>(rows[i]));
    out[i].counters = renderers[i]->render().counters;  // warm-up
  }
  for (int r = 0; r < runs; ++r)
    for (size_t i = 0; i < rows.size(); ++i) {
      const double t0 = thread_cpu_ms();
      const rst::render_output frame = renderers[i]->render();
      times[i].push_back(thread_cpu_ms() - t0);
    }
  for (size_t i = 0; i < rows.size(); ++i) out[i].ms = median(times[i]);
  return out;
}

std::string format(const char* fmt, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, a);
  return buf;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"What each effect of the scene pipeline costs, on the bundled scenes"};
  int runs = 21;
  std::string write_file;
  std::string scenes_dir = KIT_SCENES_DIR;
  cli.add_option("--runs", runs, "Renders per row; the time is their median")->check(CLI::PositiveNumber);
  cli.add_option("--write", write_file, "Write the table into this file (docs/students/effects.md)");
  cli.add_option("--scenes", scenes_dir, "The folder of the bundled scenes");
  CLI11_PARSE(cli, argc, argv);

  std::ostringstream table;
  table << "| scene | effects | ms / frame | vs. previous row | buffer bytes | fragments shaded | attributes interpolated |\n";
  table << "|---|---|---:|---:|---:|---:|---:|\n";
  for (const ladder& l : ladders()) {
    std::vector<rst::scene> rows;
    rst::scene s = rst::load_scene(scenes_dir + "/" + l.scene_file);
    for (const step& st : l.steps) {
      st.add(s.effects);
      rows.push_back(s);
    }
    const std::vector<measured> m = measure(rows, runs);
    for (size_t i = 0; i < rows.size(); ++i) {
      table << "| " << (i == 0 ? "`" + l.scene_file + "` (" + std::to_string(s.width) + " x " +
                                     std::to_string(s.height) + ")"
                               : std::string())
            << " | " << l.steps[i].label << " | " << format("%.3f", m[i].ms) << " | "
            << (i == 0 ? std::string() : format("%+.0f %%", 100 * (m[i].ms / m[i - 1].ms - 1))) << " | "
            << m[i].counters.buffer_bytes() << " | " << m[i].counters.fragments_shaded << " | "
            << m[i].counters.attributes_interpolated() << " |\n";
    }
  }
  std::ostringstream section;
  section << begin_marker << "\n\nMeasured with `effects_bench --runs " << runs
          << (write_file.empty() ? "" : " --write " + write_file) << "` (" << cpu_model() << ", "
          << std::thread::hardware_concurrency() << " hardware threads, one used"
#ifdef NDEBUG
          << ", optimised build"
#else
          << ", DEBUG build: not representative"
#endif
          << "). Each row adds one effect to the row above; the time is the median of " << runs
          << " frames in one process, in CPU time of the rendering thread, the rows of a scene measured in "
             "turns.\n\n"
          << table.str() << "\n" << end_marker << "\n";
  std::printf("%s", section.str().c_str());

  if (!write_file.empty()) {
    std::string text;
    {
      std::ifstream in(write_file);
      std::stringstream buffer;
      buffer << in.rdbuf();
      text = buffer.str();
    }
    const size_t b = text.find(begin_marker), e = text.find(end_marker);
    if (b != std::string::npos && e != std::string::npos && e > b)
      text.replace(b, e + std::string(end_marker).size() + 1 - b, section.str());
    else
      text += (text.empty() ? "" : "\n") + section.str();
    std::ofstream out(write_file);
    out << text;
    if (!out) {
      std::fprintf(stderr, "effects_bench: cannot write %s\n", write_file.c_str());
      return 1;
    }
    std::fprintf(stderr, "wrote %s\n", write_file.c_str());
  }
  return 0;
}
