#pragma once
// Little-endian byte writing and bounds-checked reading for btfx's binary formats. The reader never
// reads past its span: every read reports failure instead, so decoders check as they go.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <type_traits>
#include <vector>

namespace btfx::format {

static_assert(std::endian::native == std::endian::little, "btfx formats are little-endian; add swapping");

class ByteWriter {
public:
  template <typename T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const std::byte*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  template <typename T>
  void putArray(std::span<const T> values) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (values.empty()) return; // data() may be null
    const auto* p = reinterpret_cast<const std::byte*>(values.data());
    bytes_.insert(bytes_.end(), p, p + values.size_bytes());
  }
  void padTo(size_t alignment) {
    while (bytes_.size() % alignment) bytes_.push_back(std::byte{0});
  }
  size_t size() const { return bytes_.size(); }
  std::vector<std::byte>& bytes() { return bytes_; }

private:
  std::vector<std::byte> bytes_;
};

class ByteReader {
public:
  explicit ByteReader(std::span<const std::byte> bytes) : bytes_(bytes) {}
  template <typename T>
  bool get(T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (remaining() < sizeof(T)) return false;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return true;
  }
  // Reads count values; the caller has bounded count (the size check here is overflow safe).
  template <typename T>
  bool getArray(std::vector<T>& out, size_t count) {
    if (count > remaining() / sizeof(T)) return false;
    out.resize(count);
    if (count > 0) std::memcpy(out.data(), bytes_.data() + pos_, count * sizeof(T)); // data() may be null when empty
    pos_ += count * sizeof(T);
    return true;
  }
  bool skip(size_t n) {
    if (n > remaining()) return false;
    pos_ += n;
    return true;
  }
  bool seek(size_t offset) {
    if (offset > bytes_.size()) return false;
    pos_ = offset;
    return true;
  }
  size_t position() const { return pos_; }
  size_t remaining() const { return bytes_.size() - pos_; }

private:
  std::span<const std::byte> bytes_;
  size_t pos_ = 0;
};

} // namespace btfx::format
