#include <stdexcept>

#include "a0.h"

// A0T6: the handout's sum over j = -r..r in float, the index clamped with if statements.
std::vector<float> convolve_1d(const std::vector<float>& signal, const std::vector<float>& kernel) {
  if (kernel.size() % 2 == 0) throw std::invalid_argument("convolve_1d: the kernel has no centre (even or empty)");
  std::vector<float> out;
  const int n = static_cast<int>(signal.size());
  const int r = static_cast<int>(kernel.size()) / 2;
  for (int i = 0; i < n; i++) {
    float sum = 0;
    for (int j = -r; j <= r; j++) {
      int k = i - j;
      if (k < 0) k = 0;
      if (k >= n) k = n - 1;
      sum += kernel[r + j] * signal[k];
    }
    out.push_back(sum);
  }
  return out;
}
