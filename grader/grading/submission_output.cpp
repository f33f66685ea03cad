#include "submission_output.h"

#include <unistd.h>

#include <atomic>

#include "results/report.h"
#include "results/scoring.h"
#include "common/temp_dir.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

bool is_leftover(const std::string& name) {
  return (name.size() > 1 && name[0] == '.' && name.find(".tmp.") != std::string::npos) ||
         name.rfind(".images-", 0) == 0;
}

}  // namespace

void remove_leftovers(const fs::path& out_dir) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(out_dir, error)) {
    if (is_leftover(entry.path().filename().string())) fs::remove_all(entry.path(), error);
  }
}

grading_result grade_into(const grading_context& context, const fs::path& submission, const std::string& label,
                          const fs::path& out_dir, const fs::path& work_base, int jobs, results_format format) {
  static std::atomic<unsigned> counter{0};
  make_folder(out_dir);
  remove_leftovers(out_dir);
  const fs::path images_tmp = out_dir / (".images-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  grading_result result = grade_submission(context, submission, label, images_tmp, work_base, jobs);

  const fs::path images = out_dir / "images";
  std::error_code error;
  fs::remove_all(images, error);
  if (fs::exists(images_tmp) && !fs::is_empty(images_tmp, error)) {
    fs::rename(images_tmp, images, error);
    if (error) throw std::runtime_error("cannot move the images into " + images.string() + ": " + error.message());
    for (test_result& t : result.tests) {
      for (image_triple& triple : t.images) {
        for (fs::path* p : {&triple.yours, &triple.expected, &triple.difference}) {
          if (!p->empty()) *p = images / p->filename();
        }
      }
    }
  } else {
    fs::remove_all(images_tmp, error);
  }
  write_report(out_dir, result, *context.assignment);
  write_results(out_dir, result, *context.assignment, format);
  return result;
}

}  // namespace grader
