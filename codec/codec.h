#pragma once
// Image and video files. OpenCV's imgcodecs and videoio bring ~220 shared
// libraries (GDAL, FFmpeg, GStreamer, ...) that cost a process 150-330 ms of CPU
// to map and ~30 MB; they live in the module soccerbench-codec.so, loaded on the
// first call here, so a process that reads and writes no picture never maps them.
//
// The module is looked for at $SOCCERBENCH_CODEC_MODULE, then where
// common/locations.h says (installed, beside the executable, this build's). Errors
// inside OpenCV come back as codec::Error; a module that cannot be loaded is a
// std::runtime_error naming the paths tried.

#include <cstdint>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

struct SbCodecTable;
struct SbCodecWriter;
struct SbCodecReader;

namespace sb::codec {

/// OpenCV raised inside the module: what() is "file: reason (codec module path)".
class Error : public std::runtime_error {
 public:
  /// `file` is the image or video concerned, `reason` OpenCV's message.
  Error(const std::string& file, const std::string& reason, const std::string& module);
  /// OpenCV's message alone.
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

/// A video codec's four-character code, as cv::VideoWriter::fourcc computes it.
constexpr int Fourcc(char a, char b, char c, char d) {
  const auto byte = [](char ch) { return static_cast<std::uint32_t>(ch) & 255u; };
  return static_cast<int>(byte(a) | byte(b) << 8 | byte(c) << 16 | byte(d) << 24);
}

/// Which videoio backend opens a file.
enum class Backend {
  kAny,     ///< OpenCV's own order (cv::CAP_ANY)
  kFfmpeg,  ///< FFmpeg only (cv::CAP_FFMPEG)
};

/// Properties of an open video (the cv::CAP_PROP_* this project reads).
enum class VideoProp {
  kFps,         ///< frames per second stored in the file
  kFrameCount,  ///< frames the container claims
};

/// Decodes an image file's bytes as stored (cv::IMREAD_UNCHANGED); an empty Mat
/// when they are no image OpenCV reads. `file` names them in errors.
cv::Mat DecodeImage(const std::string& bytes, const std::string& file);

/// Writes `img` to `path`, the format by extension (cv::imwrite); false when it cannot.
bool WriteImage(const std::string& path, const cv::Mat& img);

/// True when an image writer exists for the extension of `path` (cv::haveImageWriter).
bool HaveImageWriter(const std::string& path);

/// A video file being written (cv::VideoWriter). The module is loaded by Open().
class VideoWriter {
 public:
  VideoWriter() = default;
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Opens `path` for frames of `size`; false when no backend can write it.
  bool Open(const std::string& path, int fourcc, double fps, cv::Size size, bool is_color,
            Backend backend = Backend::kAny);
  /// True between a successful Open() and Release().
  bool IsOpened() const;
  /// Appends one frame (nothing when not open).
  void Write(const cv::Mat& frame);
  /// Finishes the file.
  void Release();

 private:
  SbCodecWriter* handle_ = nullptr;
  std::string path_;
};

/// A video file being read (cv::VideoCapture). The module is loaded by Open().
class VideoReader {
 public:
  VideoReader() = default;
  ~VideoReader();
  VideoReader(const VideoReader&) = delete;
  VideoReader& operator=(const VideoReader&) = delete;

  /// Opens `path`; false when no backend can decode it.
  bool Open(const std::string& path, Backend backend = Backend::kAny);
  /// True after a successful Open().
  bool IsOpened() const;
  /// Decodes the next frame into `out`; false at the end (or when not open).
  bool Read(cv::Mat* out);
  /// Skips the next frame without decoding it; false at the end (or when not open).
  bool Grab();
  /// A property of the open video (0 when not open or unknown).
  double Get(VideoProp prop) const;

 private:
  SbCodecReader* handle_ = nullptr;
  std::string path_;
};

namespace internal {

/// The module's path by the lookup order above; throws std::runtime_error naming
/// every path tried when none holds it.
std::string FindModule();

/// dlopen()s `path` and checks its table's version; throws std::runtime_error naming
/// `path`. Not cached (the API above loads once per process).
const SbCodecTable* OpenModule(const std::string& path);

}  // namespace internal
}  // namespace sb::codec
