#include "results_file.h"

#include "common/atomic_file.h"
#include "gradescope_results.h"
#include "prairielearn_results.h"

namespace grader {

void write_results(const std::filesystem::path& out, const grading_result& result, const assignment_info& assignment,
                   results_format format) {
  const nlohmann::json results = format == results_format::prairielearn ? prairielearn_results_json(result, assignment)
                                                                        : results_json(result, assignment);
  // Text from student programs may hold invalid UTF-8: replaced, never a failure.
  write_file_atomic(out / "results.json",
                    results.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace grader
