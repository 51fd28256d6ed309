#include "base/json.h"

#include <algorithm>
#include <cmath>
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
    return nlohmann::json::parse(text);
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

std::vector<double> JsonField::numbers(size_t count) const {
  if (!value_->is_array() || value_->size() != count) fail("expected an array of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  out.reserve(count);
  for (size_t i = 0; i < count; ++i) out.push_back((*this)[i].number());
  return out;
}

} // namespace btfx
