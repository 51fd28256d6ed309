#include <doctest/doctest.h>

#include "base/error.h"

using namespace btfx;

TEST_CASE("errors name the file and the field and map to exit codes") {
  SUBCASE("input error") {
    Error e = inputError("rig.json", "cameras[1].K", "expected an array of 9 numbers");
    CHECK(e.describe() == "rig.json: cameras[1].K: expected an array of 9 numbers");
    CHECK(e.exitCode() == 2);
  }
  SUBCASE("runtime error leaves out the empty parts") {
    Error e = runtimeError("no Vulkan device found");
    CHECK(e.describe() == "no Vulkan device found");
    CHECK(e.exitCode() == 1);
  }
}

TEST_CASE("Result holds a value or an error and take() throws the error") {
  Result<int> good = 7;
  REQUIRE(good.ok());
  CHECK(good.value() == 7);
  Result<int> bad = inputError("a.bin", "header", "truncated");
  CHECK_FALSE(bad.ok());
  CHECK(bad.error().field == "header");
  CHECK_THROWS_WITH_AS(std::move(bad).take(), "a.bin: header: truncated", Failure);
}
