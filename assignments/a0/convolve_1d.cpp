#include "a0.h"

// A0T6: convolve_1d (lecture 6, filtering)
//
// Returns the discrete convolution of `signal` with `kernel`, one output sample per input sample.
// The kernel has an odd length 2r + 1 and is centred on the output sample:
//
//   out[i] = sum over j = -r..r of  kernel[r + j] * signal[i - j]
//
// For the lecture's filter (1/4, 1/2, 1/4) that is out[i] = 1/4 s[i-1] + 1/2 s[i] + 1/4 s[i+1]:
// the signal 1 3 5 3 7 1 3 8 6 4 gives out[1] = 1/4 * 1 + 1/2 * 3 + 1/4 * 5 = 3.
//
// Rules:
//   - the kernel is flipped (signal[i - j], not signal[i + j]): that changes nothing for a
//     symmetric kernel like (1/4, 1/2, 1/4), but the kernel (0, 0, 1) delays the signal by one
//     sample (out[i] = signal[i - 1]) and (1, 0, 0) advances it (out[i] = signal[i + 1]);
//   - boundary: clamp-to-edge. An index before the start reads signal[0], one past the end reads
//     the last sample, as if the end samples were repeated forever. So out[0] for the lecture's
//     signal is 1/4 * 1 + 1/2 * 1 + 1/4 * 3 = 1.5;
//   - an empty signal gives an empty output; an empty or even-length kernel has no centre:
//     throw std::invalid_argument saying so (#include <stdexcept>).
std::vector<float> convolve_1d(const std::vector<float>& signal, const std::vector<float>& kernel) {
  // TODO A0T6: for each output sample, the weighted sum of its clamped neighbours.
  return std::vector<float>(signal.size(), 0.0f);
}
