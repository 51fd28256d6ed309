#pragma once
// CRC-32 (IEEE 802.3, the zlib/PNG polynomial), the checksum of every btfx file format.
#include <cstddef>
#include <cstdint>
#include <span>

namespace btfx::format {

// Continues a CRC over more bytes: crc32(b, crc32(a)) == crc32(a + b). Start with 0.
uint32_t crc32(std::span<const std::byte> bytes, uint32_t crc = 0);

} // namespace btfx::format
