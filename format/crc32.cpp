#include "format/crc32.h"

#include <zlib.h>

namespace btfx::format {

uint32_t crc32(std::span<const std::byte> bytes, uint32_t crc) {
  // zlib's CRC-32 (the same polynomial and conditioning; several bytes a step instead of one).
  return uint32_t(crc32_z(uLong(crc), reinterpret_cast<const Bytef*>(bytes.data()), z_size_t(bytes.size())));
}

} // namespace btfx::format
