#include "likeliest_mistake.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>

namespace grader {

namespace {

// A blank output names the one of its blank models that another test of one of its tasks names alone.
void name_blank_output(test_result& t, const std::map<std::string, std::set<std::string>>& named_alone) {
  std::vector<named_mistake> shown;
  std::string task;
  for (const named_mistake& m : t.blank_mistakes)
    for (const std::string& k : t.spec.tasks) {
      const auto found = named_alone.find(k);
      if (found == named_alone.end() || !found->second.count(m.id)) continue;
      if (std::none_of(shown.begin(), shown.end(), [&](const named_mistake& s) { return s.id == m.id; }))
        shown.push_back(m);
      task = k;
    }
  if (shown.size() != 1) return;
  t.output += (t.output.empty() || t.output.back() == '\n' ? "" : "\n") + std::string("Mistake (") + shown[0].id +
              "): " + shown[0].description + " (Nothing drawn alone cannot show a mistake; other tests of " + task +
              " show " + shown[0].id + ".)\n";
  t.mistake = shown[0].id;
  t.mistakes = shown;
}

}  // namespace

void settle_mistakes(std::vector<test_result>& tests) {
  std::map<std::string, std::set<std::string>> named_alone;  // per task: the mistakes some test names alone
  for (const test_result& t : tests) {
    if (t.mistakes.size() == 1 && !t.spec.tasks.empty()) named_alone[t.spec.tasks.front()].insert(t.mistakes[0].id);
  }
  for (test_result& t : tests)
    if (t.status == test_status::failed && t.mistakes.empty() && !t.blank_mistakes.empty())
      name_blank_output(t, named_alone);
  for (test_result& t : tests) {
    if (t.mistakes.size() < 2 || t.spec.tasks.empty()) continue;
    const std::set<std::string>& alone = named_alone[t.spec.tasks.front()];
    std::vector<named_mistake> shown;
    std::copy_if(t.mistakes.begin(), t.mistakes.end(), std::back_inserter(shown),
                 [&](const named_mistake& m) { return alone.count(m.id) > 0; });
    if (shown.size() != 1) continue;
    const std::string before = mistake_lines(t.mistakes);
    const size_t at = t.output.find(before);
    if (at == std::string::npos) continue;
    std::string others;
    for (const named_mistake& m : t.mistakes) {
      if (m.id != shown[0].id) others += (others.empty() ? "" : ", ") + m.id;
    }
    const std::string after = "Mistake (" + shown[0].id + "): " + shown[0].description + " (This test alone could " +
                              "also be " + others + "; other tests of " + t.spec.tasks.front() + " show " +
                              shown[0].id + ".)\n";
    t.output.replace(at, before.size(), after);
    t.mistake = shown[0].id;
    t.mistakes = shown;
  }
}

void forget_mistakes_of_stubs(std::vector<test_result>& tests, const std::map<std::string, std::string>& stub_files) {
  for (test_result& t : tests) {
    if (t.mistakes.empty()) continue;
    std::string stub;
    for (const std::string& task : t.spec.tasks) {
      const auto found = stub_files.find(task);
      if (found != stub_files.end()) stub = found->second;
    }
    if (stub.empty()) continue;
    const std::string lines = mistake_lines(t.mistakes);
    const size_t at = t.output.find(lines);
    if (at != std::string::npos)
      t.output.replace(at, lines.size(), "Your " + stub + " is still the stub: write its task first.\n");
    t.mistake.reset();
    t.mistakes.clear();
  }
}

}  // namespace grader
