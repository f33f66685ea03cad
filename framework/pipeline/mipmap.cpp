#include "mipmap.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>

#include "texture_sampling.h"

namespace rst {

namespace {

// The next level: each texel the mean of the texels of the 2 x 2 block below it (1 x 2 or 2 x 1
// at an odd size's last row or column), rounded to 8 bits.
Texture half_size(const Texture& t) {
  const int w = std::max(1, (t.width + 1) / 2), h = std::max(1, (t.height + 1) / 2);
  cv::Mat image(h, w, CV_8UC3);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      int n = 0;
      for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di)
          if (2 * i + di < t.width && 2 * j + dj < t.height) sum += t.texel(2 * i + di, 2 * j + dj), ++n;
      const Eigen::Vector3f mean = sum / float(n);
      image.at<cv::Vec3b>(j, i) = cv::Vec3b(cv::saturate_cast<uchar>(mean.z()), cv::saturate_cast<uchar>(mean.y()),
                                            cv::saturate_cast<uchar>(mean.x()));  // BGR
    }
  return Texture(image);
}

}  // namespace

mipmap::mipmap(const Texture& base) {
  levels_.push_back(base);
  while (levels_.back().width > 1 || levels_.back().height > 1) levels_.push_back(half_size(levels_.back()));
}

float mipmap::level_of_detail(const Eigen::Vector2f& duv_dx, const Eigen::Vector2f& duv_dy) const {
  const Eigen::Vector2f size(float(levels_[0].width), float(levels_[0].height));
  const float rho = std::max(duv_dx.cwiseProduct(size).norm(), duv_dy.cwiseProduct(size).norm());
  return rho > 0 ? std::log2(rho) : -1.0f;
}

Eigen::Vector3f mipmap::sample_trilinear(const Eigen::Vector2f& uv, const Eigen::Vector2f& duv_dx,
                                         const Eigen::Vector2f& duv_dy) const {
  const float lod = level_of_detail(duv_dx, duv_dy);
  if (!(lod > 0)) return sample_bilinear(levels_[0], uv.x(), uv.y());  // also NaN
  const int last = levels() - 1;
  if (lod >= float(last)) return sample_bilinear(levels_[size_t(last)], uv.x(), uv.y());
  const int lower = int(lod);
  const float t = lod - float(lower);
  return (1 - t) * sample_bilinear(levels_[size_t(lower)], uv.x(), uv.y()) +
         t * sample_bilinear(levels_[size_t(lower) + 1], uv.x(), uv.y());
}

}  // namespace rst
