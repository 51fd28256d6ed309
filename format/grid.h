#pragma once
// The sampling grid of a polygon's texture set and the packings a compressed model stores it in: what
// the raw database, the compressed model and the engine agree on (format/FORMATS.md).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace btfx::format {

enum class Method : uint32_t {
  Svd = 0,  // texel x condition matrix B, size Nt x (Nvt Nvp Nlt Nlp)   (eigentexture)
  Tpe3 = 1, // texel x view x light tensor A, Nt x (Nvt Nvp) x (Nlt Nlp) (paper eq. 3)
  Tpe4 = 2, // texel x view x light-theta x light-phi tensor A2, Nt x (Nvt Nvp) x Nlt x Nlp
  Tucker = 3, // the 3D tensor by N-mode SVD (compress/tucker.h): core and three bases, not rank-1 terms
  // Beyond the paper: a polygon's three colour channels as one texel x view x light x colour tensor,
  // Nt x (Nvt Nvp) x (Nlt Nlp) x 3 (compress/colour_mode.h, format/colour_terms.h).
  Colour = 4,
};
constexpr Method kLastMethod = Method::Colour;
constexpr size_t kColourModeChannels = 3; // a colour-mode tensor's last mode: the model's three colour channels
std::string_view methodName(Method m);
// Parses "svd", "tpe3", "tpe4", "tucker", "colour"; false for anything else.
bool parseMethod(std::string_view name, Method& out);

// The sampling grid of a texture set: texture index = ((vt * Nvp + vp) * Nlt + lt) * Nlp + lp.
struct Grid {
  size_t texels = 0, viewTheta = 0, viewPhi = 0, lightTheta = 0, lightPhi = 0;
  size_t views() const { return viewTheta * viewPhi; }
  size_t lights() const { return lightTheta * lightPhi; }
  size_t textures() const { return views() * lights(); }
};

// Mode sizes of a method's packing. Every packing shares one element order (texel slowest, then the
// texture index); only the mode sizes differ.
std::vector<size_t> packedDims(Method m, const Grid& g);

// What the three colour channels of a model hold: RGB, or the orthonormal lum/chroma turn of it
// (compress/colour_space.h) that decoding turns back.
enum class ColourSpace : uint32_t { Rgb = 0, LumChroma = 1 };

// What is wrong with a lattice's sampling intervals (degrees: view theta, view phi, light theta, light
// phi), or empty: each is positive and finite, the azimuth steps cover at most a turn (N_theta x interval
// <= 360) and the elevation steps at most a half turn ((N_phi - 1) x interval <= 180).
std::string samplingProblem(const Grid& grid, const float stepDegrees[4]);

} // namespace btfx::format
