#pragma once
// The compressed model file's byte layout (format/FORMATS.md), shared by its writer (model_format.cpp)
// and its reader (model_file.cpp): header and entry constants, array sizes, the checksums. Internal to
// format/.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "format/grid.h"

namespace btfx::format::layout {

constexpr char kMagic[8] = {'B', 'T', 'F', 'X', 'M', 'D', 'L', '\0'};
constexpr size_t kHeaderBytes = 128;
constexpr size_t kEntryBytes = 64;
constexpr size_t kAlign = 16;
constexpr uint32_t kFlagAlpha = 1;     // header: one alpha entry per polygon follows the colour entries
constexpr uint32_t kFlagLumChroma = 2; // header: the three colour channels are lum/chroma (colour_space.h)
constexpr uint32_t kEntryHasDc = 1;
constexpr uint32_t kEntryOpaque = 2;     // alpha entries only: the polygon has no alpha (no terms, no arrays)
constexpr uint32_t kEntryFactoredDc = 4; // with kEntryHasDc: the DC block holds factors (version 4)
// Bits 3-4: the depth of the factor codes (version 4): 0 = 16 bits, 1 = 12, 2 = 10, 3 = 8.
constexpr uint32_t kEntryDepthShift = 3, kEntryDepthMask = 3u << kEntryDepthShift;
constexpr uint32_t kDepthBits[4] = {16, 12, 10, 8};
// Bit 5: the factor block is zstd-coded (version 4): u32 coded size n, then one zstd frame of n bytes whose
// content is the block as it would be stored uncoded.
constexpr uint32_t kEntryCoded = 1u << 5;
inline uint32_t depthCode(uint32_t bits) { return bits == 12 ? 1 : bits == 10 ? 2 : bits == 8 ? 3 : 0; }
// Version 5: per-polygon checksums, so a reader checks a polygon when it first reads it.
constexpr uint32_t kPolygonChecksumVersion = 5;

inline uint64_t alignUp(uint64_t v, uint64_t a) { return (v + a - 1) / a * a; }

// Bytes of a factor block of `terms` terms over `dims` at `bits` a code (uncoded).
inline uint64_t factorBytes(const std::vector<size_t>& dims, uint64_t terms, uint32_t bits = 16) {
  uint64_t n = 0;
  for (size_t d : dims) n += d;
  return (n * terms * bits + 7) / 8;
}
inline uint64_t scaleBytes(const std::vector<size_t>& dims, uint64_t terms) { return (dims.size() + 1) * terms * 4; }

// A factored DC's block: int16 x^0 [K][V], int16 x^1 [K][L], zeros to a 4-byte boundary, then f32 alpha[K],
// scale0[K], scale1[K].
inline uint64_t factoredDcVectorBytes(const Grid& g, uint64_t terms) { return (2 * terms * (g.views() + g.lights()) + 3) / 4 * 4; }
inline uint64_t factoredDcBytes(const Grid& g, uint64_t terms) { return factoredDcVectorBytes(g, terms) + 12 * terms; }

// Tucker arrays: factors U0, U1, U2 then the core (int16); scales start with u32 ranks r0, r1, r2, 0.
constexpr uint64_t kTuckerRankBytes = 16;
inline uint64_t tuckerFactorBytes(const std::vector<size_t>& dims, const uint64_t r[3]) {
  return 2 * (dims[0] * r[0] + dims[1] * r[1] + dims[2] * r[2] + r[0] * r[1] * r[2]);
}
inline uint64_t tuckerScaleBytes(const uint64_t r[3]) { return kTuckerRankBytes + 4 * (2 * r[0] + r[1] + r[2]); }

// Where one array of an entry lies in the payload (offset from the payload's start) and its stored bytes.
struct ArraySpan {
  uint64_t offset = 0, bytes = 0;
};

// A polygon's checksum (version 5): CRC-32 of its arrays as stored, entry by entry (its colour entries, then
// its alpha entry), each entry's factor block, scales and DC in that order; arrays of no bytes add nothing.
uint32_t polygonChecksum(std::span<const std::byte> payload, std::span<const ArraySpan> arrays);

struct Problem {
  std::string field, message; // empty message: none
};

// What is wrong with a model's colour-mode polygons (colour_terms.h): all three colour entries of such a
// polygon are colour-mode, channel 0's holds the terms, the others none; alpha is never colour-mode.
// method(entry) and terms(entry) describe entry p * channels + c (colour) and polygons * channels + p (alpha,
// where alphaStored(p)).
template <typename MethodOf, typename TermsOf, typename AlphaStored>
Problem colourModeProblem(size_t polygons, size_t channels, bool alpha, MethodOf method, TermsOf terms, AlphaStored alphaStored) {
  const auto tensor = [](size_t i) { return "tensor " + std::to_string(i); };
  for (size_t p = 0; p < polygons; ++p) {
    size_t colour = 0;
    for (size_t c = 0; c < channels; ++c) colour += method(p * channels + c) == Method::Colour;
    if (colour == 0) continue;
    if (channels != kColourModeChannels || colour != channels)
      return {tensor(p * channels), "a colour-mode polygon needs all of its " + std::to_string(kColourModeChannels) +
                                        " colour entries colour-mode (" + std::to_string(colour) + " of " +
                                        std::to_string(channels) + " are)"};
    for (size_t c = 1; c < channels; ++c)
      if (terms(p * channels + c) != 0)
        return {tensor(p * channels + c), "a colour-mode polygon's terms are all in its channel 0 entry"};
  }
  if (alpha)
    for (size_t p = 0; p < polygons; ++p)
      if (alphaStored(p) && method(polygons * channels + p) == Method::Colour)
        return {"alpha entry " + std::to_string(p), "alpha cannot be colour-mode"};
  return {};
}

} // namespace btfx::format::layout
