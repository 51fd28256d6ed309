#pragma once
// The size of an image from its header alone (PNG IHDR, OpenEXR dataWindow), so that a reader can
// check thousands of images without decoding them. Safe on any bytes: every length is checked first.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>

#include "base/error.h"

namespace btfx::image {

struct ImageHeader {
  int width = 0, height = 0;
  int bitDepth = 0; // 8 or 16 for PNG, 16 or 32 (half, float) reported as 32 for EXR
};

// Parses a PNG or OpenEXR header from the first bytes of a file. file names the source in errors;
// a truncated, unknown or malformed header is an input Error.
Result<ImageHeader> parseImageHeader(std::span<const std::byte> bytes, const std::string& file);

// Reads the first bytes of path and parses them; a missing file is an input Error.
Result<ImageHeader> readImageHeader(const std::filesystem::path& path);

} // namespace btfx::image
