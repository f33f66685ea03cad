// The sanity anchor of docs/students/accuracy.md: the coverage error of sample patterns on straight edges,
// against published figures for the standard multisample patterns.
#include <catch2/catch.hpp>

#include "edge_sampling_error.h"

namespace {

struct published {
  rst::sample_pattern pattern;
  double mean_abs, worst;
};

// Mean absolute coverage error and worst case for straight edges at uniformly random angles and
// offsets, as published for one sample at the centre, the Direct3D 11 standard patterns and a
// 16 x 16 grid (docs/students/accuracy.md cites them).
std::vector<published> published_figures() {
  return {{rst::sample_pattern::center(), .193, .500},     {rst::sample_pattern::standard(2), .120, .498},
          {rst::sample_pattern::standard(4), .070, .308},  {rst::sample_pattern::standard(8), .044, .226},
          {rst::sample_pattern::standard(16), .034, .170}, {rst::sample_pattern::grid(16), .002, .031}};
}

}  // namespace

TEST_CASE("edge sampling error: the standard patterns match the published figures", "[accuracy]") {
  // Bands: 50 000 random edges give the mean to about +-0.001 (its standard error); the
  // published figures are rounded to 0.001. The worst case is searched over 3600 angles.
  double previous_mean = 1;
  for (const published& p : published_figures()) {
    const kit_accuracy::edge_sampling_error e = kit_accuracy::measure_edge_sampling_error(p.pattern, 50000, 3600, 7);
    INFO(p.pattern.name << ": mean " << e.mean_abs << " (published " << p.mean_abs << "), worst " << e.worst
                        << " (published " << p.worst << ")");
    CHECK(e.mean_abs == Approx(p.mean_abs).margin(0.004));
    CHECK(e.worst == Approx(p.worst).margin(0.004));
    // More samples, less error.
    CHECK(e.mean_abs < previous_mean);
    previous_mean = e.mean_abs;
  }
}

TEST_CASE("edge sampling error: a grid's worst case is half a row of samples", "[accuracy]") {
  // An axis-aligned edge just past a row of k samples of a k x k grid: the estimate jumps by
  // 1/k while the area moves continuously, so the worst error approaches 1/(2k).
  for (int k : {2, 4, 8}) {
    const kit_accuracy::edge_sampling_error e = kit_accuracy::measure_edge_sampling_error(rst::sample_pattern::grid(k), 0, 3600, 1);
    INFO("grid " << k << "x" << k << ": worst " << e.worst);
    CHECK(e.worst >= 0.5 / k - 1e-3);
  }
}
