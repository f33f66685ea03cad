#pragma once

#include <string>

#include "pipeline_counters.h"

namespace rst {

// The counters one per line, "name: value", in the order of pipeline_counters.
std::string counters_text(const pipeline_counters& c);

}  // namespace rst
