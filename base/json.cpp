#include "base/json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace btfx {

namespace {

// Deepest nesting of arrays and objects outside strings; the parser and the destructor then never see
// a hostile depth.
size_t nestingDepth(const std::string& text) {
  size_t depth = 0, deepest = 0;
  bool inString = false, escaped = false;
  for (char c : text) {
    if (inString) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

// Levenshtein distance, for suggesting the key a typo meant.
size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

} // namespace

nlohmann::json readJsonFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Failure(inputError(file, {}, "cannot open the file: no such file"));
  if (!std::filesystem::is_regular_file(path, ec))
    throw Failure(inputError(file, {}, "is not a regular file (a folder?); expected a JSON file"));
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw Failure(inputError(file, {}, "cannot read its size: " + ec.message()));
  if (size > kMaxJsonBytes)
    throw Failure(inputError(file, {}, std::to_string(size) + " bytes; JSON files btfx reads are at most " +
                                           std::to_string(kMaxJsonBytes) + " bytes"));
  std::ifstream in(path, std::ios::binary);
  std::string text(size_t(size), '\0');
  if (!in || !in.read(text.data(), std::streamsize(text.size())))
    throw Failure(inputError(file, {}, "cannot open the file"));
  if (const size_t depth = nestingDepth(text); depth > kMaxJsonDepth)
    throw Failure(inputError(file, {}, "nested " + std::to_string(depth) + " levels deep; at most " +
                                           std::to_string(kMaxJsonDepth) + " are read"));
  try {
    // A key given twice in one object is ambiguous (nlohmann keeps the last): refused, named. The
    // callback sees keys in document order; one set of keys per open object.
    std::vector<std::vector<std::string>> open;
    std::string duplicate;
    const auto callback = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
      if (event == nlohmann::json::parse_event_t::object_start) open.emplace_back();
      else if (event == nlohmann::json::parse_event_t::object_end && !open.empty()) open.pop_back();
      else if (event == nlohmann::json::parse_event_t::key && !open.empty() && duplicate.empty()) {
        const std::string key = parsed.get<std::string>();
        if (std::find(open.back().begin(), open.back().end(), key) != open.back().end()) duplicate = key;
        else open.back().push_back(key);
      }
      return true;
    };
    nlohmann::json doc = nlohmann::json::parse(text, callback);
    if (!duplicate.empty()) throw Failure(inputError(file, duplicate, "key given twice in one object (which one is meant?)"));
    return doc;
  } catch (const nlohmann::json::parse_error& e) {
    throw Failure(inputError(file, "byte " + std::to_string(e.byte), "not valid JSON"));
  } catch (const nlohmann::json::out_of_range&) {
    throw Failure(inputError(file, {}, "a number is too large for a double (at most about 1.8e308)"));
  } catch (const nlohmann::json::exception& e) {
    throw Failure(inputError(file, {}, std::string("not valid JSON: ") + e.what()));
  }
}

void JsonField::fail(const std::string& message) const {
  throw Failure(inputError(file_, path_.empty() ? "(top level)" : path_, message));
}

bool JsonField::has(const std::string& key) const { return value_->is_object() && value_->contains(key); }

JsonField JsonField::operator[](const std::string& key) const {
  if (!value_->is_object()) fail("expected an object");
  const std::string child = path_.empty() ? key : path_ + "." + key;
  auto it = value_->find(key);
  if (it == value_->end()) JsonField(*value_, file_, child).fail("missing field");
  return JsonField(*it, file_, child);
}

JsonField JsonField::operator[](size_t index) const {
  if (!value_->is_array()) fail("expected an array");
  const std::string child = path_ + "[" + std::to_string(index) + "]";
  if (index >= value_->size()) JsonField(*value_, file_, child).fail("missing element");
  return JsonField((*value_)[index], file_, child);
}

size_t JsonField::size() const {
  if (!value_->is_array()) fail("expected an array");
  return value_->size();
}

double JsonField::number() const {
  if (!value_->is_number()) fail("expected a number");
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}

int64_t JsonField::integer(int64_t lo, int64_t hi) const {
  if (!value_->is_number_integer()) fail("expected an integer");
  const int64_t v = value_->get<int64_t>();
  if (v < lo || v > hi) fail("expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                            std::to_string(v));
  return v;
}

std::string JsonField::string() const {
  if (!value_->is_string()) fail("expected a string");
  return value_->get<std::string>();
}

bool JsonField::boolean() const {
  if (!value_->is_boolean()) fail("expected true or false");
  return value_->get<bool>();
}

double JsonField::number(double lo, double hi) const {
  const double v = number();
  if (v < lo || v > hi) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "expected a number in [%g, %g], got %g", lo, hi, v);
    fail(buffer);
  }
  return v;
}

void JsonField::expectKeys(std::initializer_list<const char*> known) const {
  if (!value_->is_object()) fail("expected an object");
  for (const auto& item : value_->items()) {
    const std::string& key = item.key();
    if (std::any_of(known.begin(), known.end(), [&](const char* k) { return key == k; })) continue;
    std::string best;
    size_t bestDistance = 3; // a near miss: at most two edits
    for (const char* k : known)
      if (const size_t d = editDistance(key, k); d < bestDistance) bestDistance = d, best = k;
    std::string message = "unknown key";
    if (!best.empty()) message += " (did you mean \"" + best + "\"?)";
    else {
      message += "; known keys:";
      for (const char* k : known) message += std::string(" ") + k;
    }
    JsonField(item.value(), file_, path_.empty() ? key : path_ + "." + key).fail(message);
  }
}

std::vector<double> JsonField::numbers(size_t count) const {
  if (!value_->is_array() || value_->size() != count) fail("expected an array of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  out.reserve(count);
  for (size_t i = 0; i < count; ++i) out.push_back((*this)[i].number());
  return out;
}

} // namespace btfx
