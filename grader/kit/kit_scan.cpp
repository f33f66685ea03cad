#include "kit_scan.h"

#include <algorithm>
#include <cctype>
#include <set>

#include "common/atomic_file.h"
#include "common/content_hash.h"
#include "evaluation/data/gzip_file.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

// The end of the string or character literal that starts at `i` (the index past its closing quote).
size_t literal_end(const std::string& s, size_t i) {
  const char quote = s[i];
  for (++i; i < s.size(); ++i) {
    if (s[i] == '\\') {
      ++i;
    } else if (s[i] == quote || s[i] == '\n') {
      return i + 1;
    }
  }
  return s.size();
}

std::string without_comments(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size();) {
    if (s.compare(i, 2, "//") == 0) {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (s.compare(i, 2, "/*") == 0) {
      const size_t end = s.find("*/", i + 2);
      i = end == std::string::npos ? s.size() : end + 2;
      out += ' ';
    } else if (s[i] == '"' || s[i] == '\'') {
      const size_t end = literal_end(s, i);
      out.append(s, i, end - i);
      i = end;
    } else {
      out += s[i++];
    }
  }
  return out;
}

std::string without_whitespace(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (!std::isspace(static_cast<unsigned char>(c))) out += c;
  }
  return out;
}

// The index of the brace that closes the one at `open` (code without comments).
size_t matching_brace(const std::string& code, size_t open) {
  int depth = 0;
  for (size_t i = open; i < code.size(); ++i) {
    if (code[i] == '"' || code[i] == '\'') {
      i = literal_end(code, i) - 1;
    } else if (code[i] == '{') {
      ++depth;
    } else if (code[i] == '}' && --depth == 0) {
      return i;
    }
  }
  return code.size();
}

bool has_word(const std::string& text, const std::string& word) {
  for (size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    const bool before = at == 0 || !(std::isalnum(static_cast<unsigned char>(text[at - 1])) || text[at - 1] == '_');
    const size_t after_at = at + word.size();
    const bool after = after_at >= text.size() ||
                       !(std::isalnum(static_cast<unsigned char>(text[after_at])) || text[after_at] == '_');
    if (before && after) return true;
  }
  return false;
}

// Function bodies in code[begin, end), a namespace or class scope.
void collect_bodies(const std::string& code, size_t begin, size_t end, std::vector<std::string>& bodies) {
  size_t head = begin;
  for (size_t i = begin; i < end; ++i) {
    const char c = code[i];
    if (c == '"' || c == '\'') {
      i = literal_end(code, i) - 1;
    } else if (c == ';' || c == '}') {
      head = i + 1;
    } else if (c == '{') {
      const size_t close = std::min(matching_brace(code, i), end);
      const std::string before = code.substr(head, i - head);
      if (has_word(before, "namespace") ||
          ((has_word(before, "struct") || has_word(before, "class") || has_word(before, "union")) &&
           before.find('(') == std::string::npos) ||
          before.find("extern \"C\"") != std::string::npos) {
        collect_bodies(code, i + 1, close, bodies);
      } else if (before.find('(') != std::string::npos && before.find('=') == std::string::npos) {
        bodies.push_back(without_whitespace(code.substr(i, close + 1 - i)));
      }
      i = close;
      head = close + 1;
    }
  }
}

bool is_binary(const std::string& content) { return content.find('\0') != std::string::npos; }

// By its first bytes, whatever its name.
bool is_gzip(const std::string& content) { return content.compare(0, 2, "\x1f\x8b") == 0; }

// `needle` in `text` not as part of a longer name (letters, digits, '_' and '-' around it).
bool has_token(const std::string& text, const std::string& needle) {
  const auto name_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; };
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) {
    const size_t after = at + needle.size();
    if ((at == 0 || !name_char(text[at - 1])) && (after >= text.size() || !name_char(text[after]))) return true;
  }
  return false;
}

}  // namespace

std::string normalised_code(const std::string& source) { return without_whitespace(without_comments(source)); }

std::vector<std::string> function_bodies(const std::string& source) {
  const std::string code = without_comments(source);
  std::vector<std::string> bodies;
  collect_bodies(code, 0, code.size(), bodies);
  return bodies;
}

void add_reference_bodies(kit_secrets& secrets, const manifest& kit) {
  std::error_code error;
  for (const auto& [name, a] : kit.assignments) {
    const fs::path dir = kit.root / "reference" / name;
    for (const auto& entry : fs::directory_iterator(dir, error)) {
      if (!entry.is_regular_file()) continue;
      const fs::path stub = kit.root / "assignments" / name / entry.path().filename();
      std::set<std::string> stub_bodies;
      if (fs::exists(stub)) {
        for (const std::string& body : function_bodies(read_file(stub))) stub_bodies.insert(body);
      }
      const std::string where = "reference/" + name + "/" + entry.path().filename().string();
      for (const std::string& body : function_bodies(read_file(entry.path()))) {
        if (!stub_bodies.count(body)) secrets.bodies.emplace(body, where);
      }
    }
  }
}

std::string file_content_hash(const fs::path& file) { return content_hash().add_file(file).hex(); }

void add_hidden_test(kit_secrets& secrets, const std::string& id, const fs::path& test_file,
                     const std::vector<fs::path>& output_dirs) {
  secrets.hidden_ids.insert(id);
  secrets.hidden_file_names.insert(test_file.filename().string());
  const auto add = [&](const fs::path& file, const std::string& what) {
    secrets.hidden_contents.emplace(file_content_hash(file), what);
    secrets.largest_hidden = std::max(secrets.largest_hidden, fs::file_size(file));
  };
  add(test_file, "the hidden test file " + test_file.filename().string());
  std::error_code error;
  for (const fs::path& dir : output_dirs) {
    for (const auto& entry : fs::directory_iterator(dir, error)) {
      if (entry.is_regular_file())
        add(entry.path(), "the reference's " + entry.path().filename().string() + " for the hidden test " + id);
    }
  }
}

std::vector<kit_leak> scan_kit(const fs::path& kit_dir, const kit_secrets& secrets) {
  std::vector<kit_leak> leaks;
  std::vector<fs::path> files;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(kit_dir, error); !error && it != fs::recursive_directory_iterator();
       it.increment(error)) {
    if (it->is_regular_file()) files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    const fs::path relative = fs::relative(file, kit_dir);
    const auto leak = [&](const std::string& what) { leaks.push_back({relative, what}); };
    if (secrets.hidden_file_names.count(file.filename().string()))
      leak("has the name of a hidden test file");
    const std::string content = read_file(file);
    const auto hidden = secrets.hidden_contents.find(content_hash().add(content).hex());
    if (hidden != secrets.hidden_contents.end()) leak("is " + hidden->second);
    if (is_gzip(content)) {
      // What it inflates to, up to the largest hidden content (beyond, it is none of them).
      const gzip_content inflated = read_gzip_file(file, secrets.largest_hidden);
      const auto packed = inflated.bytes ? secrets.hidden_contents.find(content_hash().add(*inflated.bytes).hex())
                                         : secrets.hidden_contents.end();
      if (packed != secrets.hidden_contents.end()) leak("is " + packed->second + ", compressed");
      if (!inflated.bytes && !inflated.over_bound)
        leak("cannot be inflated, so the scan cannot look into it: " + inflated.error);
    }
    if (is_binary(content)) continue;
    for (const std::string& id : secrets.hidden_ids) {
      if (has_token(content, id)) leak("names the hidden test " + id);
    }
    const std::string plain = without_whitespace(content), code = normalised_code(content);
    for (const auto& [body, where] : secrets.bodies) {
      if (plain.find(body) != std::string::npos || code.find(body) != std::string::npos)
        leak("holds a function body of " + where + ": " + body.substr(0, 60) + (body.size() > 60 ? "..." : ""));
    }
  }
  return leaks;
}

}  // namespace grader
