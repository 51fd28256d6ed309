#pragma once
// Beyond the paper: a channel tensor's DC (one mean per texture, a views x lights matrix) stored as its
// leading singular terms instead of 2 bytes per texture (format/quantized.h, QuantizedDc::factors). The
// DC of a turntable capture varies smoothly with view and light, so a few terms hold it: 2 (V + L) + 12
// bytes a term against 2 V L + 4 dense. Whatever the terms leave stays in the AC part, which the stopping
// rule checks, so the rule holds either way.
#include <cstddef>
#include <vector>

#include "compress/quantize.h"

namespace btfx::compress {

// The fewest leading singular terms of dc (dc[v * lights + l]) whose error after quantisation, counted
// over every texel (texels * ||dc - expansion||^2), is at most budgetSquared; the dense DC (quantizeDc)
// where that many terms would take as many bytes.
QuantizedDc factorDc(const std::vector<double>& dc, size_t views, size_t lights, size_t texels, double budgetSquared);

} // namespace btfx::compress
