#pragma once

// Runs fn(0) .. fn(count - 1) on up to `jobs` threads. The first exception is rethrown once
// every started call has returned.

#include <cstddef>
#include <functional>

namespace grader {

void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& fn);

}  // namespace grader
