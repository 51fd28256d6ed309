#include "base/json.h"

#include <cmath>
#include <fstream>

namespace btfx {

nlohmann::json readJsonFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Failure(inputError(path.string(), {}, "cannot open the file"));
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw Failure(inputError(path.string(), "byte " + std::to_string(e.byte), "not valid JSON"));
  } catch (const nlohmann::json::exception& e) {
    // The parser's other error: out_of_range.406, a number no double holds (1e999).
    throw Failure(inputError(path.string(), {}, std::string("not valid JSON: ") + e.what()));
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
