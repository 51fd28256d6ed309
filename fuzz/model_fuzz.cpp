// The compressed model reader (format/model_format.h) on arbitrary bytes, from memory: once as given,
// then with the trailing CRC-32 recomputed, so that mutations reach the sections behind the checksum.
#include <cstring>
#include <span>
#include <vector>

#include "format/crc32.h"
#include "format/model_format.h"
#include "fuzz/fuzz_target.h"

namespace {

void decode(std::span<const uint8_t> bytes) {
  try {
    (void)btfx::format::decodeModel(std::as_bytes(bytes), "fuzz.btfm");
  } catch (const btfx::Failure&) {
  }
}

} // namespace

BTFX_FUZZ_TARGET(model)(const uint8_t* data, size_t size) {
  decode(std::span(data, size));
  if (size < 4) return 0;
  std::vector<uint8_t> fixed(data, data + size);
  const uint32_t crc = btfx::format::crc32(std::as_bytes(std::span(fixed).first(size - 4)));
  if (std::memcmp(&crc, data + size - 4, 4) == 0) return 0;
  std::memcpy(fixed.data() + size - 4, &crc, 4);
  decode(fixed);
  return 0;
}
