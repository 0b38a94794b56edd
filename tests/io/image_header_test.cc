// Image headers read before decoding: the declared size against what the
// encoder was asked to write (OpenCV's PNG and JPEG writers are the truth).

#include "io/image_header.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "io/files.h"

namespace sb::io {
namespace {

std::string Encode(const std::string& ext, int width, int height, std::vector<int> params = {}) {
  std::vector<unsigned char> buf;
  const cv::Mat img(height, width, CV_8UC3, cv::Scalar(0, 120, 255));
  EXPECT_TRUE(cv::imencode(ext, img, buf, params));
  return std::string(buf.begin(), buf.end());
}

std::string RefusalOf(const std::string& bytes) {
  try {
    ReadImageHeader(bytes, "f.img");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ImageHeaderTest, PngAndJpegSizesAsEncoded) {
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{640, 480}, {1, 1}, {317, 2049}}) {
    const ImageHeader png = ReadImageHeader(Encode(".png", w, h), "f.png");
    EXPECT_EQ(png.format, "PNG");
    EXPECT_EQ(png.width, w);
    EXPECT_EQ(png.height, h);
    // Baseline and progressive JPEG (SOF0, SOF2), the latter after JFIF and other segments.
    for (const bool progressive : {false, true}) {
      const ImageHeader jpg = ReadImageHeader(
          Encode(".jpg", w, h, {cv::IMWRITE_JPEG_PROGRESSIVE, progressive ? 1 : 0}), "f.jpg");
      EXPECT_EQ(jpg.format, "JPEG");
      EXPECT_EQ(jpg.width, w) << progressive;
      EXPECT_EQ(jpg.height, h) << progressive;
    }
  }
}

TEST(ImageHeaderTest, HugeDeclaredSizeIsReadWithoutDecoding) {
  // IHDR of 100000 x 70000 and nothing else: the header alone says it.
  std::string png("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\x01\x86\xa0\0\x01\x11\x70\x08\x02\0\0\0", 29);
  const ImageHeader h = ReadImageHeader(png, "f.png");
  EXPECT_EQ(h.width, 100000);
  EXPECT_EQ(h.height, 70000);
  // JPEG: SOI, SOF0 declaring 65535 x 60000 (width x height), EOI.
  const std::string jpg(
      "\xFF\xD8\xFF\xC0\0\x11\x08\xEA\x60\xFF\xFF\x03\x01\x11\0\x02\x11\0\x03\x11\0\xFF\xD9", 23);
  const ImageHeader j = ReadImageHeader(jpg, "f.jpg");
  EXPECT_EQ(j.width, 65535);
  EXPECT_EQ(j.height, 60000);
}

TEST(ImageHeaderTest, CutShortOrForeignHeadersAreRefused) {
  const std::string png = Encode(".png", 64, 48);
  const std::string jpg = Encode(".jpg", 64, 48);
  EXPECT_NE(RefusalOf(png.substr(0, 20)).find("f.img: not a readable PNG/JPEG image (PNG"),
            std::string::npos);
  EXPECT_NE(RefusalOf(jpg.substr(0, 40)).find("f.img: not a readable PNG/JPEG image (JPEG"),
            std::string::npos);
  EXPECT_NE(RefusalOf("BM\x36\x10\0\0").find("neither PNG nor JPEG"), std::string::npos);
  EXPECT_NE(RefusalOf(std::string("\xFF\xD8\xFF\xD9", 4)).find("without a frame header"),
            std::string::npos);
  // A zero width is refused by the header, whatever the decoder would make of it.
  std::string zero = png;
  zero[16] = zero[17] = zero[18] = zero[19] = '\0';
  EXPECT_NE(RefusalOf(zero).find("PNG declaring 0x48"), std::string::npos);
}

TEST(ImageHeaderTest, DecodeRefusesBeforeAllocating) {
  std::string png("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\x01\x86\xa0\0\x01\x11\x70\x08\x02\0\0\0", 29);
  try {
    DecodeCameraImage(png, "f.png", {640, 480}, false);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "f.png: image is 100000x70000 (PNG header), over the 8192x8192 limit");
  }
  // Within the cap but not the calibration's size: refused from the header too.
  try {
    DecodeCameraImage(Encode(".jpg", 320, 240), "f.jpg", {640, 480}, false);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "f.jpg: image is 320x240, calibration is 640x480");
  }
  EXPECT_EQ(DecodeCameraImage(Encode(".png", 640, 480), "f.png", {640, 480}, false).size(),
            cv::Size(640, 480));
}

}  // namespace
}  // namespace sb::io
