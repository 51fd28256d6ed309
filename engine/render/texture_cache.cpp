#include "engine/render/texture_cache.h"

#include "base/error.h"

namespace btfx::engine {

constexpr uint32_t kNone = ~0u;

TextureCache::TextureCache(uint32_t slots)
    : owner_(slots, ~0ull), lastUsed_(slots, 0), prev_(slots), next_(slots), head_(0), tail_(slots ? slots - 1 : 0) {
  if (slots == 0) throw Failure(runtimeError("TextureCache: zero slots"));
  map_.reserve(slots);
  for (uint32_t s = 0; s < slots; ++s) {
    prev_[s] = s == 0 ? kNone : s - 1;
    next_[s] = s + 1 == slots ? kNone : s + 1;
  }
}

void TextureCache::unlink(uint32_t slot) {
  if (prev_[slot] != kNone) next_[prev_[slot]] = next_[slot];
  else head_ = next_[slot];
  if (next_[slot] != kNone) prev_[next_[slot]] = prev_[slot];
  else tail_ = prev_[slot];
}

void TextureCache::touch(uint32_t slot) {
  if (slot == head_) return;
  unlink(slot); // not the head, so the list keeps one
  prev_[slot] = kNone;
  next_[slot] = head_;
  prev_[head_] = slot;
  head_ = slot;
}

void TextureCache::discard(uint32_t slot) {
  if (owner_[slot] == ~0ull) return;
  map_.erase(owner_[slot]);
  owner_[slot] = ~0ull;
  lastUsed_[slot] = 0;
  // To the tail: an empty slot is the next one taken.
  if (slot == tail_) return;
  unlink(slot); // not the tail, so the list keeps one
  prev_[slot] = tail_;
  next_[slot] = kNone;
  next_[tail_] = slot;
  tail_ = slot;
}

uint32_t TextureCache::slotFor(uint32_t polygon, uint32_t view, uint32_t light, bool& fresh) {
  const uint64_t k = key(polygon, view, light);
  if (auto it = map_.find(k); it != map_.end()) {
    lastUsed_[it->second] = frame_;
    touch(it->second);
    fresh = false;
    return it->second;
  }
  // The tail is the least recently used slot (empty slots have never been used); when it was used in
  // this frame, so was every slot.
  const uint32_t best = tail_;
  if (owner_[best] != ~0ull && lastUsed_[best] == frame_)
    throw Failure(runtimeError("the frame needs more than the texture cache's " + std::to_string(slots()) +
                               " slots; make the cache larger"));
  if (owner_[best] != ~0ull) map_.erase(owner_[best]);
  owner_[best] = k;
  lastUsed_[best] = frame_;
  map_[k] = best;
  touch(best);
  fresh = true;
  return best;
}

} // namespace btfx::engine
