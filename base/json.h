#pragma once
// Reading JSON documents whose every bad field gets an Error naming the file and the field's path
// ("cameras[2].K"). The btfx readers of rig files and scene files are built on these.
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/error.h"

namespace btfx {

constexpr size_t kMaxJsonBytes = 64u << 20; // rig and scene files are kilobytes
constexpr size_t kMaxJsonDepth = 64;         // btfx's own files nest 4 deep

// Parses the whole file; a missing file, a folder, a syntax error, a number beyond a double, a key given
// twice in one object, a file over kMaxJsonBytes or nested deeper than kMaxJsonDepth is an input Error
// naming the file (and the key).
nlohmann::json readJsonFile(const std::filesystem::path& path);

// A view of one JSON value, its file and its path within the file, for readers that check as they go.
class JsonField {
public:
  JsonField(const nlohmann::json& value, std::string file, std::string path = {})
      : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

  bool has(const std::string& key) const;
  JsonField operator[](const std::string& key) const; // throws: missing field
  JsonField operator[](size_t index) const;           // throws: missing element
  size_t size() const;                                // throws: not an array

  double number() const;                        // throws: not a finite number
  int64_t integer(int64_t lo, int64_t hi) const; // throws: not an integer in [lo, hi]
  std::string string() const;
  bool boolean() const;
  std::vector<double> numbers(size_t count) const; // exactly count finite numbers
  // A finite number in [lo, hi]; the error gives the range accepted.
  double number(double lo, double hi) const;
  bool isObject() const { return value_->is_object(); }
  bool isArray() const { return value_->is_array(); }
  bool isNumber() const { return value_->is_number(); }
  bool isString() const { return value_->is_string(); }

  // Throws unless this is an object whose every key is one of `known`: the error names the first unknown
  // key and, for a near miss (a typo), the known key it was probably meant to be.
  void expectKeys(std::initializer_list<const char*> known) const;

  [[noreturn]] void fail(const std::string& message) const;
  const nlohmann::json& json() const { return *value_; }
  const std::string& path() const { return path_; }

private:
  const nlohmann::json* value_;
  std::string file_;
  std::string path_;
};

} // namespace btfx
