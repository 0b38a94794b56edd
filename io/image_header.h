#pragma once
// The size an image file declares in its header (PNG IHDR, JPEG SOF), read
// before decoding so that a small file cannot make the decoder allocate a huge
// image.

#include <string>
#include <string_view>

namespace sb::io {

/// The largest width or height of an image read (a camera frame is 640 x 480).
inline constexpr int kMaxImageSide = 8192;

/// An image file's format and declared size.
struct ImageHeader {
  std::string format;  ///< "PNG" or "JPEG"
  long width = 0;      ///< pixels, as declared (PNG up to 2^31 - 1, JPEG up to 65535)
  long height = 0;     ///< pixels, as declared
};

/// Reads the header of a PNG or JPEG held in `bytes`. Throws ConfigError
/// "path: not a readable PNG/JPEG image (why)" for any other content, a header
/// cut short or a zero dimension (`path` only names the file).
ImageHeader ReadImageHeader(std::string_view bytes, const std::string& path);

}  // namespace sb::io
