#include "gradebook.h"
#include "common/points_text.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>

#include "common/atomic_file.h"

namespace grader {
namespace fs = std::filesystem;

std::string csv_field(const std::string& text) {
  // A spreadsheet reads a cell that starts with =, +, - or @ (or a tab or a carriage return,
  // before one) as a formula: such a cell gets a leading ' and quotes, so it is text (OWASP's
  // advice on CSV injection).
  const bool formula = !text.empty() && std::string("=+-@\t\r").find(text[0]) != std::string::npos;
  if (!formula && text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = formula ? "\"'" : "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::vector<gradebook_row> read_gradebook(const fs::path& out, const std::vector<std::string>& names,
                                          const std::vector<test_spec>& tests) {
  std::vector<gradebook_row> rows;
  for (const std::string& name : names) {
    gradebook_row row;
    row.submission = name;
    row.scores.assign(tests.size(), "");
    try {
      const nlohmann::json results = nlohmann::json::parse(read_file(out / name / "results.json"));
      row.total = results.at("score").get<double>();
      const nlohmann::json& list = results.at("tests");
      std::set<std::string> mistakes;
      // Tests are written in the order of `tests`; match by position, then by name.
      for (size_t i = 0; i < list.size(); ++i) {
        const std::string test_name = list[i].value("name", "");
        size_t column = tests.size();
        if (i < tests.size() && tests[i].name == test_name) {
          column = i;
        } else {
          for (size_t k = 0; k < tests.size(); ++k) {
            if (tests[k].name == test_name) column = k;
          }
        }
        if (column < tests.size()) row.scores[column] = points_text(list[i].value("score", 0.0));
        for (const auto& tag : list[i].value("tags", nlohmann::json::array())) {
          if (tag.is_string() && tag.get<std::string>().rfind("mistake:", 0) == 0)
            mistakes.insert(tag.get<std::string>().substr(8));
        }
      }
      row.mistakes.assign(mistakes.begin(), mistakes.end());
      row.graded = true;
    } catch (const std::exception&) {
      row.graded = false;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string gradebook_csv(const std::vector<gradebook_row>& rows, const std::vector<test_spec>& tests) {
  std::string csv = "submission,total";
  for (const test_spec& t : tests) csv += "," + csv_field(t.id);
  csv += ",mistakes\n";
  // The points of each test, so the table says what each column is out of.
  double max = 0;
  for (const test_spec& t : tests) max += t.bonus ? 0 : t.points;
  csv += "(points)," + points_text(max);
  for (const test_spec& t : tests) csv += "," + points_text(t.points);
  csv += ",\n";
  for (const gradebook_row& row : rows) {
    csv += csv_field(row.submission) + "," + (row.graded ? points_text(row.total) : "not graded");
    for (const std::string& score : row.scores) csv += "," + score;
    std::string mistakes;
    for (const std::string& m : row.mistakes) mistakes += (mistakes.empty() ? "" : " ") + m;
    csv += "," + csv_field(mistakes) + "\n";
  }
  return csv;
}

}  // namespace grader
