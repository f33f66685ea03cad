// rst::sample_pattern (framework/course/sample_pattern.h): offsets from the pixel's lower-left corner.
#include <catch2/catch.hpp>
#include <stdexcept>

#include "sample_pattern.h"

namespace {

void check_offsets(const rst::sample_pattern& p, int expected_count, float centre_tolerance) {
  INFO("pattern '" << p.name << "'");
  REQUIRE(p.count() == expected_count);
  Eigen::Vector2f sum = Eigen::Vector2f::Zero();
  for (int i = 0; i < p.count(); ++i) {
    INFO("offset " << i << " = (" << p.offsets[i].transpose() << ") must be inside the pixel, in [0, 1]^2");
    CHECK((p.offsets[i].array() >= 0.0f).all());
    CHECK((p.offsets[i].array() <= 1.0f).all());
    for (int j = 0; j < i; ++j) {
      INFO("offsets " << j << " and " << i << " coincide: a repeated sample adds cost and no information");
      CHECK((p.offsets[i] - p.offsets[j]).norm() > 1e-6f);
    }
    sum += p.offsets[i];
  }
  const Eigen::Vector2f mean = sum / float(p.count());
  INFO("mean (" << mean.transpose() << "): a pattern off the centre shifts the whole image");
  CHECK((mean - Eigen::Vector2f(0.5f, 0.5f)).norm() <= centre_tolerance);
}

}  // namespace

TEST_CASE("sample_pattern::center is one sample at the pixel centre", "[samples]") {
  const auto p = rst::sample_pattern::center();
  REQUIRE(p.count() == 1);
  CHECK(p.offsets[0] == Eigen::Vector2f(0.5f, 0.5f));
}

TEST_CASE("sample_pattern::grid(k) is k*k sub-pixel centres", "[samples]") {
  for (int k = 1; k <= 5; ++k) check_offsets(rst::sample_pattern::grid(k), k * k, 1e-5f);
  // The course's 2x2: the centres of the four quarter pixels.
  const auto g = rst::sample_pattern::grid(2);
  for (const Eigen::Vector2f& q : {Eigen::Vector2f(0.25f, 0.25f), Eigen::Vector2f(0.75f, 0.25f),
                                   Eigen::Vector2f(0.25f, 0.75f), Eigen::Vector2f(0.75f, 0.75f)}) {
    bool found = false;
    for (const auto& o : g.offsets) found = found || (o - q).norm() < 1e-6f;
    INFO("grid(2) must contain (" << q.transpose() << ")");
    CHECK(found);
  }
}

TEST_CASE("sample_pattern::standard(n) for n = 1, 2, 4, 8, 16", "[samples]") {
  // Direct3D's tables are centred for 1..8 samples; the 16-sample table's mean is 1/32 pixel off.
  for (int n : {1, 2, 4, 8, 16}) check_offsets(rst::sample_pattern::standard(n), n, 1.0f / 16);
  CHECK(rst::sample_pattern::standard(1).offsets[0] == Eigen::Vector2f(0.5f, 0.5f));
  // Direct3D's 2-sample position (4, 4)/16 is right and *down* of the centre; this kit's y is up,
  // so it is (0.75, 0.25) here.
  CHECK(rst::sample_pattern::standard(2).offsets[0].isApprox(Eigen::Vector2f(0.75f, 0.25f)));
}

TEST_CASE("sample_pattern rejects counts it has no pattern for", "[samples]") {
  CHECK_THROWS_AS(rst::sample_pattern::grid(0), std::invalid_argument);
  CHECK_THROWS_AS(rst::sample_pattern::grid(-2), std::invalid_argument);
  CHECK_THROWS_AS(rst::sample_pattern::grid(65), std::invalid_argument);
  for (int n : {0, 3, 5, 32, -4}) {
    INFO("standard(" << n << ")");
    CHECK_THROWS_AS(rst::sample_pattern::standard(n), std::invalid_argument);
  }
  CHECK_THROWS_WITH(rst::sample_pattern::standard(3), Catch::Contains("1, 2, 4, 8 or 16"));
}
