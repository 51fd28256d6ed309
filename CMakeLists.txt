cmake_minimum_required(VERSION 3.21) # Vulkan::glslangValidator needs 3.21
project(btfx VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(BTFX_CI "CI build: warnings as errors, ASan + UBSan" OFF)
option(BTFX_WERROR "Treat warnings as errors" ${BTFX_CI})
option(BTFX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" ${BTFX_CI})
option(BTFX_TESTS "Build the test suites" ON)
option(BTFX_FUZZ "libFuzzer targets of the readers (clang; fuzz/, scripts/fuzz.sh)" OFF)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(BtfxCompilerCache)
include(BtfxArch)
include(BtfxWarnings)
include(BtfxShaders)
if(BTFX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BTFX_FUZZ needs clang (CC=clang-14 CXX=clang++-14)")
  endif()
  # Every library instrumented for the fuzzer and sanitized; the fuzz executables add libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(OpenEXR CONFIG REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(glfw3 CONFIG REQUIRED)
find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
set(MPI_CXX_SKIP_MPICXX ON) # the C API only (the C++ bindings are deprecated)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(ZLIB REQUIRED)

# Dependency arrows point one way (the README's diagram; tests/layering checks every include):
# base <- image, format; format <- compress <- cluster (MPI); image <- capture <- acquire (+ format); format, image <- engine;
# bench links the stages it measures (compress, acquire, capture, engine); the btfx command (cli/) links everything.
add_subdirectory(shaders)
add_subdirectory(base)
add_subdirectory(image)
add_subdirectory(format)
add_subdirectory(compress)
add_subdirectory(cluster)
add_subdirectory(capture)
add_subdirectory(acquire)
add_subdirectory(engine)
add_subdirectory(scene)
add_subdirectory(bench)
add_subdirectory(cli)

if(BTFX_TESTS)
  enable_testing()
  find_package(doctest CONFIG REQUIRED)
  add_subdirectory(tests)
endif()

# The readers' fuzz targets (BTFX_FUZZ), or their corpus replay among the tests.
add_subdirectory(fuzz)
