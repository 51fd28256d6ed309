#include "image/image_header.h"

#include <cstring>
#include <optional>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace btfx::image {
namespace {

// An EXR header with its channel list rarely passes a few kilobytes; 64 KiB bounds the read.
constexpr size_t kMaxHeaderBytes = 64 * 1024;

uint32_t bigEndian32(const std::byte* p) {
  return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | uint32_t(p[3]);
}

int32_t littleEndian32(const std::byte* p) {
  return int32_t(uint32_t(p[0]) | (uint32_t(p[1]) << 8) | (uint32_t(p[2]) << 16) | (uint32_t(p[3]) << 24));
}

Result<ImageHeader> parsePng(std::span<const std::byte> b, const std::string& file) {
  // 8-byte signature, then the IHDR chunk: length 13, "IHDR", width, height, depth, colour type.
  if (b.size() < 8 + 8 + 13) return inputError(file, "PNG header", "truncated");
  if (bigEndian32(&b[8]) != 13 || std::memcmp(&b[12], "IHDR", 4) != 0)
    return inputError(file, "PNG header", "first chunk is not IHDR");
  ImageHeader h;
  const uint32_t w = bigEndian32(&b[16]), hh = bigEndian32(&b[20]);
  if (w == 0 || hh == 0 || w > 65535 || hh > 65535)
    return inputError(file, "PNG header", "image size " + std::to_string(w) + "x" + std::to_string(hh) + " is out of range");
  h.width = int(w);
  h.height = int(hh);
  h.bitDepth = int(b[24]);
  const int colourType = int(b[25]);
  if (h.bitDepth != 8 && h.bitDepth != 16)
    return inputError(file, "PNG header", "bit depth " + std::to_string(h.bitDepth) + " (expected 8 or 16)");
  if (colourType != 0 && colourType != 2 && colourType != 4 && colourType != 6 && !(colourType == 3 && h.bitDepth == 8))
    return inputError(file, "PNG header", "unknown colour type " + std::to_string(colourType));
  return h;
}

// OpenEXR reads the value of an attribute of a type it knows by the type, not by the size the file
// declares, so where the two disagree it reads on from a different place than a walk by sizes does (and
// may then allocate what garbage declares). So a known type's declared size must be its value's: the
// fixed sizes, a channel list parsed to its end, a preview's pixels. Empty if the value is consistent.
std::string exrValueProblem(const std::string& type, std::span<const std::byte> v) {
  static const std::pair<const char*, size_t> fixed[] = {
      {"box2i", 16},  {"box2f", 16},    {"compression", 1}, {"lineOrder", 1}, {"envmap", 1},  {"deepImageState", 1},
      {"float", 4},   {"int", 4},       {"double", 8},      {"v2i", 8},       {"v2f", 8},     {"v2d", 16},
      {"v3i", 12},    {"v3f", 12},      {"v3d", 24},        {"m33f", 36},     {"m33d", 72},   {"m44f", 64},
      {"m44d", 128},  {"rational", 8},  {"timecode", 8},    {"keycode", 28},  {"chromaticities", 32},
      {"tiledesc", 9}};
  for (const auto& [name, bytes] : fixed)
    if (type == name) return v.size() == bytes ? "" : "a " + type + " of " + std::to_string(v.size()) + " bytes (it has " + std::to_string(bytes) + ")";
  if (type == "chlist") {
    // Channels: name\0, pixel type (int32), pLinear (1), reserved (3), x and y sampling (int32 each); a \0 ends them.
    size_t at = 0;
    while (true) {
      const size_t start = at;
      while (at < v.size() && v[at] != std::byte{0}) ++at;
      if (at >= v.size()) return "a channel list without its end";
      if (at - start > 255) return "a channel name longer than 255 bytes";
      ++at;
      if (at - start == 1) break; // the empty name that ends the list
      if (at + 16 > v.size()) return "a truncated channel list";
      at += 16;
    }
    return at == v.size() ? "" : "a channel list shorter than its attribute";
  }
  if (type == "preview") {
    if (v.size() < 8) return "a truncated preview";
    const uint64_t w = uint32_t(littleEndian32(&v[0])), h = uint32_t(littleEndian32(&v[4]));
    return 8 + 4 * w * h == v.size() ? "" : "a preview whose size is not its pixels'";
  }
  return {};
}

Result<ImageHeader> parseExr(std::span<const std::byte> b, const std::string& file) {
  // magic (4), version and flags (4), then attributes: name\0 type\0 int32 size, value; an empty name ends them.
  // Every attribute is walked, not only up to dataWindow: OpenEXR allocates an attribute's declared size
  // before reading it (the fuzzer found 700-byte files that made it allocate and clear gigabytes).
  // Multi-part and deep files (flags 0x1000, 0x800), which btfx never writes, are refused.
  const uint32_t flags = uint32_t(littleEndian32(&b[4]));
  if (flags & 0x1800u) return inputError(file, "EXR header", "a multi-part or deep EXR file (btfx reads single-part scanline or tiled images)");
  std::optional<ImageHeader> header;
  size_t at = 8;
  auto readString = [&](std::string& out) -> bool {
    out.clear();
    while (at < b.size() && b[at] != std::byte{0}) {
      out.push_back(char(b[at++]));
      if (out.size() > 255) return false;
    }
    if (at >= b.size()) return false;
    ++at; // the terminating zero
    return true;
  };
  std::string name, type;
  while (true) {
    if (!readString(name)) return inputError(file, "EXR header", "truncated or malformed attribute name");
    if (name.empty()) break;
    if (!readString(type)) return inputError(file, "EXR header", "truncated attribute " + name);
    if (at + 4 > b.size()) return inputError(file, "EXR header", "truncated attribute " + name);
    const int32_t size = littleEndian32(&b[at]);
    at += 4;
    if (size < 0 || size_t(size) > b.size() - at) return inputError(file, "EXR header", "truncated attribute " + name);
    if (const std::string problem = exrValueProblem(type, b.subspan(at, size_t(size))); !problem.empty())
      return inputError(file, "EXR header", "attribute " + name + ": " + problem);
    if (name == "dataWindow") {
      if (type != "box2i" || size != 16) return inputError(file, "EXR header", "dataWindow is not a box2i");
      const int64_t x0 = littleEndian32(&b[at]), y0 = littleEndian32(&b[at + 4]);
      const int64_t x1 = littleEndian32(&b[at + 8]), y1 = littleEndian32(&b[at + 12]);
      const int64_t w = x1 - x0 + 1, h = y1 - y0 + 1;
      if (w < 1 || h < 1 || w > 65535 || h > 65535) return inputError(file, "EXR header", "dataWindow out of range");
      if (header) return inputError(file, "EXR header", "two dataWindow attributes");
      header = ImageHeader{int(w), int(h), 32};
    }
    at += size_t(size);
  }
  if (!header) return inputError(file, "EXR header", "no dataWindow attribute");
  return *header;
}

} // namespace

Result<ImageHeader> parseImageHeader(std::span<const std::byte> bytes, const std::string& file) {
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  static const unsigned char kExr[4] = {0x76, 0x2F, 0x31, 0x01};
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPng, 8) == 0) return parsePng(bytes, file);
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kExr, 4) == 0) return parseExr(bytes, file);
  return inputError(file, {}, "not a PNG or OpenEXR image (or truncated)");
}

Result<ImageHeader> readImageHeader(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return inputError(path.string(), {}, "cannot open the image");
  std::vector<std::byte> bytes(kMaxHeaderBytes);
  in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size()));
  bytes.resize(size_t(in.gcount()));
  return parseImageHeader(bytes, path.string());
}

} // namespace btfx::image
