#include "a0.h"

// A0T7: box_filter_3x3 (lecture 6, filtering)
//
// Returns the 3x3 box-filtered (blurred) copy of a single-channel image: each output pixel is the
// mean of the 3x3 block of input pixels centred on it,
//
//   out(x, y) = 1/9 * sum over dx, dy in {-1, 0, 1} of  in(x + dx, y + dy).
//
// Layout: the image is `width` x `height` floats stored row by row, pixel (x, y) at index
// y * width + x (x = column, y = row).
//
// Rules:
//   - boundary: clamp-to-edge (replicate). A neighbour outside the image reads the nearest pixel
//     inside it: in(clamp(x + dx, 0, width - 1), clamp(y + dy, 0, height - 1)). So a constant
//     image stays constant (up to float rounding), borders included, and a 1x1 image is unchanged;
//   - read from the input only (write into a new vector), never from pixels already blurred;
//   - every output pixel averages exactly 9 reads (clamped ones included). Mind integer division:
//     1 / 9 * sum is 0 * sum; write sum / 9.0f;
//   - width or height below 1, or image.size() != width * height: throw std::invalid_argument
//     saying which (#include <stdexcept>).
std::vector<float> box_filter_3x3(const std::vector<float>& image, int width, int height) {
  // TODO A0T7: the mean of each clamped 3x3 neighbourhood.
  return std::vector<float>(image.size(), 0.0f);
}
