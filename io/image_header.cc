#include "io/image_header.h"

#include <cstdint>

#include "io/files.h"

namespace sb::io {
namespace {

std::uint32_t Big(std::string_view b, std::size_t at, int n) {
  std::uint32_t v = 0;
  for (int k = 0; k < n; ++k) v = (v << 8) | static_cast<unsigned char>(b[at + k]);
  return v;
}

[[noreturn]] void Refuse(const std::string& path, const std::string& why) {
  throw ConfigError(path + ": not a readable PNG/JPEG image (" + why + ")");
}

// Start-of-frame markers: baseline, extended, progressive, lossless, with
// Huffman or arithmetic coding (C4 = DHT, C8 = JPG, CC = DAC are not frames).
bool IsSof(unsigned m) { return m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC; }

ImageHeader Jpeg(std::string_view b, const std::string& path) {
  std::size_t at = 2;  // after SOI
  while (true) {
    // Markers are 0xFF, any fill 0xFF bytes, then the code.
    if (at >= b.size() || static_cast<unsigned char>(b[at]) != 0xFF) {
      Refuse(path, "JPEG without a frame header");
    }
    while (at < b.size() && static_cast<unsigned char>(b[at]) == 0xFF) ++at;
    if (at >= b.size()) Refuse(path, "JPEG header cut short");
    const unsigned m = static_cast<unsigned char>(b[at++]);
    if (m == 0x01 || (m >= 0xD0 && m <= 0xD7)) continue;                      // no length field
    if (m == 0xD9 || m == 0xDA) Refuse(path, "JPEG without a frame header");  // EOI, SOS first
    if (at + 2 > b.size()) Refuse(path, "JPEG header cut short");
    const std::uint32_t len = Big(b, at, 2);
    if (len < 2) Refuse(path, "JPEG segment of length " + std::to_string(len));
    if (IsSof(m)) {
      // Length, precision, then height and width.
      if (len < 7 || at + 7 > b.size()) Refuse(path, "JPEG frame header cut short");
      ImageHeader h{"JPEG", static_cast<long>(Big(b, at + 5, 2)),
                    static_cast<long>(Big(b, at + 3, 2))};
      if (h.width == 0 || h.height == 0) Refuse(path, "JPEG frame of zero width or height");
      return h;
    }
    at += len;
  }
}

}  // namespace

ImageHeader ReadImageHeader(std::string_view b, const std::string& path) {
  constexpr std::string_view kPng("\x89PNG\r\n\x1a\n", 8);
  if (b.substr(0, 8) == kPng) {
    // Signature, then the IHDR chunk first: length, "IHDR", width, height.
    if (b.size() < 24 || b.substr(12, 4) != "IHDR") Refuse(path, "PNG without its IHDR header");
    ImageHeader h{"PNG", static_cast<long>(Big(b, 16, 4)), static_cast<long>(Big(b, 20, 4))};
    if (h.width == 0 || h.height == 0 || h.width > 0x7FFFFFFF || h.height > 0x7FFFFFFF) {
      Refuse(path, "PNG declaring " + std::to_string(h.width) + "x" + std::to_string(h.height));
    }
    return h;
  }
  if (b.size() >= 3 && static_cast<unsigned char>(b[0]) == 0xFF &&
      static_cast<unsigned char>(b[1]) == 0xD8 && static_cast<unsigned char>(b[2]) == 0xFF) {
    return Jpeg(b, path);
  }
  Refuse(path, "neither PNG nor JPEG");
}

}  // namespace sb::io
