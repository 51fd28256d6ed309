#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "base/json.h"

using namespace btfx;

namespace {
std::string errorOf(auto&& fn) {
  try {
    fn();
  } catch (const Failure& f) {
    CHECK(f.error().kind == ErrorKind::Input);
    return f.error().describe();
  }
  return "(no error)";
}
} // namespace

TEST_CASE("checked JSON fields name the file and the path of a bad field") {
  const nlohmann::json doc = nlohmann::json::parse(R"({"cameras": [{"K": [1, 2, 3]}], "count": 12.5, "name": 3})");
  JsonField root(doc, "rig.json");
  CHECK(errorOf([&] { root["cameras"][0]["K"].numbers(9); }) ==
        "rig.json: cameras[0].K: expected an array of 9 numbers");
  CHECK(errorOf([&] { root["cameras"][1]; }) == "rig.json: cameras[1]: missing element");
  CHECK(errorOf([&] { root["lamps"]; }) == "rig.json: lamps: missing field");
  CHECK(errorOf([&] { root["count"].integer(1, 100); }) == "rig.json: count: expected an integer");
  CHECK(errorOf([&] { root["name"].string(); }) == "rig.json: name: expected a string");
  CHECK(root["cameras"][0]["K"].numbers(3) == std::vector<double>{1, 2, 3});
}

TEST_CASE("readJsonFile reports a missing file and a syntax error as input errors") {
  const std::filesystem::path dir = std::filesystem::path(BTFX_TEST_OUTPUT_DIR) / "json";
  std::filesystem::create_directories(dir);
  CHECK(errorOf([&] { readJsonFile(dir / "absent.json"); }).find("cannot open the file") != std::string::npos);
  std::ofstream(dir / "bad.json") << R"({"format": )";
  CHECK(errorOf([&] { readJsonFile(dir / "bad.json"); }).find("not valid JSON") != std::string::npos);
}

TEST_CASE("readJsonFile refuses a folder, a number beyond a double, deep nesting and a huge file, naming the file") {
  const std::filesystem::path dir = std::filesystem::path(BTFX_TEST_OUTPUT_DIR) / "json_hostile";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "rig.json");
  CHECK(errorOf([&] { readJsonFile(dir / "rig.json"); }) ==
        (dir / "rig.json").string() + ": is not a regular file (a folder?); expected a JSON file");
  std::ofstream(dir / "big.json") << R"({"fx": 1e999})";
  CHECK(errorOf([&] { readJsonFile(dir / "big.json"); }) ==
        (dir / "big.json").string() + ": a number is too large for a double (at most about 1.8e308)");
  std::ofstream(dir / "deep.json") << std::string(1000000, '[') << std::string(1000000, ']');
  CHECK(errorOf([&] { readJsonFile(dir / "deep.json"); }) ==
        (dir / "deep.json").string() + ": nested 1000000 levels deep; at most 64 are read");
  // Brackets inside strings are not nesting; 64 levels are read.
  std::ofstream(dir / "strings.json") << std::string(64, '[') << R"("[[[[\"{{{{")" << std::string(64, ']');
  CHECK(readJsonFile(dir / "strings.json").is_array());
  std::ofstream(dir / "huge.json").close();
  std::filesystem::resize_file(dir / "huge.json", kMaxJsonBytes + 1); // sparse: no disk used
  CHECK(errorOf([&] { readJsonFile(dir / "huge.json"); }).find("JSON files btfx reads are at most") != std::string::npos);
}
