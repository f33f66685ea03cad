#include <stdexcept>

#include "a0.h"

// A0T6, a correct submission written differently from the reference: the loop runs over kernel
// taps k = 0..2r, reading the signal at i + r - k, clamped by hand.
std::vector<float> convolve_1d(const std::vector<float>& signal, const std::vector<float>& kernel) {
  if (kernel.size() % 2 != 1) throw std::invalid_argument("convolve_1d: the kernel length must be odd");
  const int n = int(signal.size()), r = int(kernel.size()) / 2;
  std::vector<float> out(signal.size(), 0.0f);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < int(kernel.size()); ++k) {
      int j = i + r - k;
      if (j < 0) j = 0;
      if (j > n - 1) j = n - 1;
      out[i] += kernel[k] * signal[j];
    }
  return out;
}
