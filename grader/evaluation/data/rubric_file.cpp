#include "evaluation/data/rubric_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/points_text.h"
#include "evaluation/mistakes.h"

namespace grader {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

[[noreturn]] void fail(const fs::path& file, const std::string& field, const std::string& what) {
  throw spec_error(file.string() + (field.empty() ? "" : ": \"" + field + "\"") + ": " + what);
}

std::string text_field(const fs::path& file, const json& j, const std::string& key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_string() || j[key].get<std::string>().empty())
    fail(file, where + key, "expected a non-empty string");
  return j[key];
}

double points_field(const fs::path& file, const json& j, const std::string& where) {
  if (!j.contains("points") || !j["points"].is_number() || !(j["points"].get<double>() >= 0))
    fail(file, where + "points", "expected a number >= 0");
  return j["points"];
}

json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) fail(file, "", "cannot be read (every assignment needs its rubric file)");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    fail(file, "", std::string("is not valid JSON: ") + e.what());
  }
}

rubric_row read_row(const fs::path& file, const json& row, const std::string& where) {
  if (!row.is_object()) fail(file, where.substr(0, where.size() - 1), "expected an object");
  rubric_row out;
  out.id = text_field(file, row, "id", where);
  out.title = text_field(file, row, "title", where);
  out.checks = text_field(file, row, "checks", where);
  out.points = points_field(file, row, where);
  if (row.contains("bonus")) {
    if (!row["bonus"].is_boolean()) fail(file, where + "bonus", "expected true or false");
    out.bonus = row["bonus"];
  }
  return out;
}

// A convention recognised by a model: {id, title, share, accept, feedback, about}.
rubric_convention read_model_convention(const fs::path& file, const json& c, const std::string& where) {
  rubric_convention out;
  out.by_model = true;
  out.id = text_field(file, c, "id", where);
  out.title = text_field(file, c, "title", where);
  out.feedback = text_field(file, c, "feedback", where);
  const std::vector<std::string>& models = convention_models();
  if (std::find(models.begin(), models.end(), out.id) == models.end()) {
    std::string known;
    for (const std::string& m : models) known += (known.empty() ? "" : ", ") + m;
    fail(file, where + "id", "\"" + out.id + "\" is not a convention the grader recognises by a model (" + known + ")");
  }
  for (const char* key : {"row", "points"})
    if (c.contains(key))
      fail(file, where + key, "a convention recognised by a model (with \"share\") is weighed in every test it "
                              "applies to: it has no row or points");
  if (!c["share"].is_number() || !(c["share"].get<double>() >= 0 && c["share"].get<double>() <= 1))
    fail(file, where + "share", "expected a number from 0 to 1 (the share of a test's points it costs)");
  out.share = c["share"];
  if (c.contains("accept")) {
    if (!c["accept"].is_boolean()) fail(file, where + "accept", "expected true or false");
    out.accept = c["accept"];
  }
  return out;
}

rubric_convention read_convention(const fs::path& file, const json& c, const std::string& where,
                                  const std::vector<rubric_row>& rows) {
  if (!c.is_object()) fail(file, where.substr(0, where.size() - 1), "expected an object");
  if (c.contains("share")) return read_model_convention(file, c, where);
  if (c.contains("accept")) fail(file, where + "accept", "only a convention recognised by a model (with \"share\") has it");
  rubric_convention out;
  out.id = text_field(file, c, "id", where);
  out.title = text_field(file, c, "title", where);
  out.row = text_field(file, c, "row", where);
  out.feedback = text_field(file, c, "feedback", where);
  out.points = points_field(file, c, where);
  const auto row = std::find_if(rows.begin(), rows.end(), [&](const rubric_row& r) { return r.id == out.row; });
  if (row == rows.end()) fail(file, where + "row", "\"" + out.row + "\" is not one of the rows");
  if (out.points > row->points + 1e-9)
    fail(file, where + "points", points_text(out.points) + " is more than the row \"" + out.row + "\" has (" +
                                     points_text(row->points) + ")");
  return out;
}

const rubric_row& row_named(const rubric& r, const std::string& id) {
  for (const rubric_row& row : r.rows) {
    if (row.id == id) return row;
  }
  fail(r.file, "conventions", "names the row \"" + id + "\", which is not in the file");
}

// What a failed test of the convention adds to its feedback.
std::string convention_note(const rubric_convention& c, const rubric_row& row) {
  const std::string counts = c.points <= 0 ? "counts it for no points"
                                           : "counts it for " + points_text(c.points) + " of the row's " +
                                                 points_text(row.points) + " points";
  return c.feedback + " This course's rubric " + counts + " (" + c.title + ", row \"" + row.id + "\").";
}

}  // namespace

rubric load_rubric(const fs::path& file) {
  const json j = read_json(file);
  if (!j.is_object() || !j.contains("rows") || !j["rows"].is_array() || j["rows"].empty())
    fail(file, "rows", "expected a non-empty array of rows {id, title, points, checks, bonus}");
  rubric r;
  r.file = file;
  for (size_t i = 0; i < j["rows"].size(); ++i) {
    rubric_row row = read_row(file, j["rows"][i], "rows[" + std::to_string(i) + "].");
    for (const rubric_row& before : r.rows) {
      if (before.id == row.id) fail(file, "rows[" + std::to_string(i) + "].id", "\"" + row.id + "\" is listed twice");
    }
    r.rows.push_back(row);
  }
  if (j.contains("conventions")) {
    if (!j["conventions"].is_array()) fail(file, "conventions", "expected an array of {id, title, row, points, feedback}");
    for (size_t i = 0; i < j["conventions"].size(); ++i) {
      const std::string where = "conventions[" + std::to_string(i) + "].";
      rubric_convention c = read_convention(file, j["conventions"][i], where, r.rows);
      for (const rubric_convention& before : r.conventions) {
        if (before.id == c.id) fail(file, where + "id", "\"" + c.id + "\" is listed twice");
      }
      r.conventions.push_back(c);
    }
  }
  return r;
}

void weigh_conventions(std::vector<test_spec>& tests, const rubric& r) {
  for (test_spec& t : tests) {
    for (const rubric_convention& c : r.conventions)
      if (c.by_model) t.model_conventions[c.id] = {c.accept ? 1.0 : 1.0 - c.share, c.title};
  }
  for (const test_spec& t : tests) {
    if (t.convention.empty()) continue;
    const bool known = std::any_of(r.conventions.begin(), r.conventions.end(),
                                   [&](const rubric_convention& c) { return c.id == t.convention; });
    if (!known) fail(t.file, "convention", "\"" + t.convention + "\" is not a convention of " + r.file.string());
  }
  for (const rubric_convention& c : r.conventions) {
    if (c.by_model) continue;
    const rubric_row& row = row_named(r, c.row);
    double own = 0, others = 0;
    size_t own_tests = 0;
    for (const test_spec& t : tests) {
      if (t.convention == c.id && t.rubric != c.row)
        fail(t.file, "rubric", "a test of the convention \"" + c.id + "\" must be in its row \"" + c.row + "\"");
      if (t.rubric != c.row) continue;
      (t.convention == c.id ? own : others) += t.points;
      own_tests += t.convention == c.id;
    }
    if (own_tests == 0) continue;  // the tests of this convention were not loaded (another folder)
    const double rest = row.points - c.points;
    if (rest > 1e-9 && others <= 0)
      fail(r.file, "conventions", "the row \"" + c.row + "\" has no other tests with points to share " +
                                      points_text(rest) + " points");
    for (test_spec& t : tests) {
      if (t.rubric != c.row) continue;
      if (t.convention == c.id) {
        t.points = own > 0 ? c.points * t.points / own : c.points / double(own_tests);
        t.convention_note = convention_note(c, row);
      } else if (others > 0) {
        t.points = rest * t.points / others;
      }
    }
  }
}

}  // namespace grader
