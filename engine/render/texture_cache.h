#pragma once
// The decode path's texture cache bookkeeping on the CPU: which (polygon, view, light) texture each slot
// of the GPU cache (engine/vk/texel_buffer.h) holds, with least-recently-used reuse across frames.
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace btfx::engine {

// Assigns cache slots to textures. Slots of textures used in the current frame are never reused within
// it; otherwise the least recently used slot is taken (empty slots first). Every call is O(1): the
// slots form a list in order of use, most recent first.
class TextureCache {
public:
  explicit TextureCache(uint32_t slots);
  void beginFrame() { ++frame_; }
  // The slot of a texture; `fresh` is set when the texture must be decoded into it. Throws
  // Failure(Runtime) when one frame needs more textures than the cache has slots.
  uint32_t slotFor(uint32_t polygon, uint32_t view, uint32_t light, bool& fresh);
  // Empties a slot (its texture is no longer cached): for textures given slots in a frame that is then
  // not drawn, whose decodes never ran.
  void discard(uint32_t slot);
  // Whether the texture has a slot (without marking it used).
  bool contains(uint32_t polygon, uint32_t view, uint32_t light) const { return map_.count(key(polygon, view, light)) != 0; }
  // Whether slotFor can give a new texture a slot in this frame (some slot is not used in it).
  bool canClaim() const { return owner_[tail_] == ~0ull || lastUsed_[tail_] != frame_; }
  uint32_t slots() const { return uint32_t(owner_.size()); }
  size_t resident() const { return map_.size(); }

private:
  static uint64_t key(uint32_t polygon, uint32_t view, uint32_t light) {
    return (uint64_t(polygon) << 32) | (uint64_t(view) << 16) | light;
  }
  uint64_t frame_ = 0;
  std::unordered_map<uint64_t, uint32_t> map_; // texture -> slot
  std::vector<uint64_t> owner_;                // slot -> texture key, or ~0
  std::vector<uint64_t> lastUsed_;             // slot -> frame
  std::vector<uint32_t> prev_, next_;          // the use list: slot -> neighbours (kNone at the ends)
  uint32_t head_ = 0, tail_ = 0;               // most and least recently used slot
  void unlink(uint32_t slot);                  // takes a slot out of the use list
  void touch(uint32_t slot);                   // moves a slot to the head
};

} // namespace btfx::engine
