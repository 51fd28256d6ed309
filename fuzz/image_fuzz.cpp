// PNG/EXR loading (image/linear_image.h): the header parser on the bytes, then the one decoder on them as
// a file, with and without alpha. The codecs (libpng, OpenEXR through OpenCV) are Debian's; the decoder
// checks the header's size before handing the file over.
#include "image/image_header.h"
#include "image/linear_image.h"
#include "fuzz/fuzz_target.h"

BTFX_FUZZ_TARGET(image)(const uint8_t* data, size_t size) {
  try {
    (void)btfx::image::parseImageHeader(std::as_bytes(std::span(data, size)), "fuzz.img");
    const std::filesystem::path path = btfx::fuzz::writeScratch("fuzz.img", std::span(data, size));
    (void)btfx::image::readLinear(path, btfx::image::Channels::Bgr);
    (void)btfx::image::readLinear(path, btfx::image::Channels::Bgra);
  } catch (const btfx::Failure&) {
  }
  return 0;
}
