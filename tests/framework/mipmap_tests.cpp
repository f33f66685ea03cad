// Mipmaps and trilinear filtering (framework/pipeline/mipmap.h).
#include <catch2/catch.hpp>

#include <opencv2/core.hpp>

#include "mipmap.h"
#include "texture_sampling.h"

namespace {

// A grey texture whose texel (i, j) is `value(i, j)` (row 0 at the top).
template <class Value>
Texture grey_texture(int width, int height, Value value) {
  cv::Mat image(height, width, CV_8UC1);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) image.at<uchar>(j, i) = uchar(value(i, j));
  return Texture(image);
}

}  // namespace

TEST_CASE("mipmap: levels halve down to 1 x 1, each texel the mean of the 2 x 2 below", "[mipmap]") {
  const Texture base = grey_texture(8, 4, [](int i, int j) { return 10 * i + 40 * j; });
  const rst::mipmap m(base);
  REQUIRE(m.levels() == 4);  // 8x4, 4x2, 2x1, 1x1
  CHECK(m.level(1).width == 4);
  CHECK(m.level(1).height == 2);
  CHECK(m.level(3).width == 1);
  CHECK(m.level(3).height == 1);
  // Level 1 texel (1, 0): texels (2..3, 0..1) of level 0 = 20, 30, 60, 70: mean 45.
  CHECK(m.level(1).texel(1, 0).x() == Approx(45));
  // The last level is the mean of the whole texture: 10 * 3.5 + 40 * 1.5 = 95.
  CHECK(m.level(3).texel(0, 0).x() == Approx(95).margin(1));
}

TEST_CASE("mipmap: odd sizes average what is there", "[mipmap]") {
  const Texture base = grey_texture(3, 1, [](int i, int) { return i == 2 ? 200 : 100; });
  const rst::mipmap m(base);
  REQUIRE(m.levels() == 3);  // 3x1, 2x1, 1x1
  CHECK(m.level(1).texel(0, 0).x() == Approx(100));
  CHECK(m.level(1).texel(1, 0).x() == Approx(200));  // the last column alone
}

TEST_CASE("trilinear: the level of detail follows the footprint", "[mipmap]") {
  const Texture base = grey_texture(64, 64, [](int i, int j) { return (i + j) % 2 ? 255 : 0; });
  const rst::mipmap m(base);
  // One texel per pixel: level 0; four texels per pixel: level 2; half a texel: magnified.
  CHECK(m.level_of_detail({1.0f / 64, 0}, {0, 1.0f / 64}) == Approx(0).margin(1e-5));
  CHECK(m.level_of_detail({4.0f / 64, 0}, {0, 1.0f / 64}) == Approx(2).margin(1e-5));
  CHECK(m.level_of_detail({0.5f / 64, 0}, {0, 0.5f / 64}) < 0);
  // Magnified, trilinear is level 0's bilinear.
  const Eigen::Vector2f uv(0.3f, 0.6f), small(0.25f / 64, 0);
  CHECK(m.sample_trilinear(uv, small, small).isApprox(rst::sample_bilinear(base, uv.x(), uv.y())));
  // A footprint far wider than the texture reads the last level: the checkerboard's mean grey.
  const Eigen::Vector3f far = m.sample_trilinear(uv, {4, 0}, {0, 4});
  CHECK(far.x() == Approx(127.5).margin(1));
  // Between two levels it blends them: at level 1.5, half of each.
  const Eigen::Vector2f mid(std::pow(2.0f, 1.5f) / 64, 0);
  const Eigen::Vector3f expected = 0.5f * rst::sample_bilinear(m.level(1), uv.x(), uv.y()) +
                                   0.5f * rst::sample_bilinear(m.level(2), uv.x(), uv.y());
  CHECK(m.sample_trilinear(uv, mid, {0, 0}).isApprox(expected, 1e-4f));
}
