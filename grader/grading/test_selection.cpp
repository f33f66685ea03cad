#include "test_selection.h"

#include <algorithm>
#include <stdexcept>

namespace grader {

namespace {

bool contains(const std::vector<std::string>& items, const std::string& item) {
  return std::find(items.begin(), items.end(), item) != items.end();
}

}  // namespace

test_filter selection_filter(const test_selection& selection, const manifest& kit, const std::string& name,
                             const std::vector<std::filesystem::path>& extra_test_dirs, const test_filter& eligible_or_all,
                             const std::string& kind) {
  const test_filter eligible = eligible_or_all ? eligible_or_all : [](const test_spec&) { return true; };
  const assignment_info& assignment = kit.assignment(name);
  const std::vector<test_spec> all = load_assignment_tests(kit, name, extra_test_dirs);
  for (const std::string& id : selection.tasks) {
    if (std::none_of(assignment.tasks.begin(), assignment.tasks.end(), [&](const task_file& t) { return t.id == id; }))
      throw std::invalid_argument("--task " + id + ": not a task of " + assignment.name);
  }
  for (const std::string& id : selection.test_ids) {
    if (std::none_of(all.begin(), all.end(), [&](const test_spec& t) { return t.id == id && eligible(t); }))
      throw std::invalid_argument("--test " + id + ": not a " + kind + " of " + assignment.name + " (grader list " +
                                  assignment.name + " shows them)");
  }
  return [selection, eligible](const test_spec& t) {
    const bool task_named = selection.tasks.empty() || std::any_of(t.tasks.begin(), t.tasks.end(), [&](const std::string& id) {
                              return contains(selection.tasks, id);
                            });
    return eligible(t) && task_named && (selection.test_ids.empty() || contains(selection.test_ids, t.id));
  };
}

}  // namespace grader
