#include <algorithm>
#include <stdexcept>

#include "a0.h"

// A0T6 reference: centred, flipped kernel; indices clamped to the signal.
std::vector<float> convolve_1d(const std::vector<float>& signal, const std::vector<float>& kernel) {
  if (kernel.empty() || kernel.size() % 2 == 0)
    throw std::invalid_argument("convolve_1d: the kernel needs an odd length to have a centre sample");
  const long n = long(signal.size()), r = long(kernel.size() / 2);
  std::vector<float> out(signal.size());
  for (long i = 0; i < n; ++i) {
    double sum = 0.0;
    for (long j = -r; j <= r; ++j) sum += double(kernel[r + j]) * signal[std::clamp(i - j, 0L, n - 1)];
    out[i] = float(sum);
  }
  return out;
}
