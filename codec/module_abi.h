#pragma once
// The boundary between the codec front end (codec.cc, linked into every program)
// and soccerbench-codec.so (module.cc, the only code that links imgcodecs and
// videoio). One extern "C" entry point gives a table of plain functions; no
// exception crosses it: each function returns nullptr, or OpenCV's message
// (valid until the calling thread's next call into the module).
//
// Both sides are built together against the same libopencv_core and libstdc++,
// so cv::Mat passes by pointer; the version guards against a module of another build.

#include <cstddef>
#include <cstdint>

#include <opencv2/core.hpp>

extern "C" {

/// A cv::VideoWriter inside the module.
struct SbCodecWriter;
/// A cv::VideoCapture inside the module.
struct SbCodecReader;

/// Bump on any change of this table.
inline constexpr std::uint32_t kSbCodecAbiVersion = 1;

/// The module's functions. Integer flags are 0 / 1; `backend` is codec::Backend,
/// `prop` codec::VideoProp (the module maps them to OpenCV's constants).
struct SbCodecTable {
  std::uint32_t version;  ///< kSbCodecAbiVersion of the module's build
  std::uint32_t size;     ///< sizeof(SbCodecTable) of the module's build

  /// cv::imdecode(bytes, cv::IMREAD_UNCHANGED); an empty `out` when not an image.
  const char* (*decode_image)(const char* bytes, std::size_t n, cv::Mat* out);
  /// cv::imwrite(path, img); `ok` is its result.
  const char* (*write_image)(const char* path, const cv::Mat* img, int* ok);
  /// cv::haveImageWriter(path).
  const char* (*have_image_writer)(const char* path, int* ok);

  /// A new, closed writer.
  const char* (*writer_new)(SbCodecWriter** out);
  /// cv::VideoWriter::open(path, api, fourcc, fps, size, is_color); `opened` its result.
  const char* (*writer_open)(SbCodecWriter* w, const char* path, int backend, int fourcc,
                             double fps, int width, int height, int is_color, int* opened);
  /// cv::VideoWriter::isOpened().
  const char* (*writer_is_opened)(SbCodecWriter* w, int* opened);
  /// cv::VideoWriter::write(img).
  const char* (*writer_write)(SbCodecWriter* w, const cv::Mat* img);
  /// cv::VideoWriter::release().
  const char* (*writer_release)(SbCodecWriter* w);
  /// Destroys the writer (releasing it first, as its destructor does).
  void (*writer_delete)(SbCodecWriter* w);

  /// A new, closed reader.
  const char* (*reader_new)(SbCodecReader** out);
  /// cv::VideoCapture::open(path, api); `opened` its result.
  const char* (*reader_open)(SbCodecReader* r, const char* path, int backend, int* opened);
  /// cv::VideoCapture::isOpened().
  const char* (*reader_is_opened)(SbCodecReader* r, int* opened);
  /// cv::VideoCapture::read(out); `ok` its result.
  const char* (*reader_read)(SbCodecReader* r, cv::Mat* out, int* ok);
  /// cv::VideoCapture::grab(); `ok` its result.
  const char* (*reader_grab)(SbCodecReader* r, int* ok);
  /// cv::VideoCapture::get(prop).
  const char* (*reader_get)(SbCodecReader* r, int prop, double* value);
  /// Destroys the reader.
  void (*reader_delete)(SbCodecReader* r);
};

/// The module's one exported symbol.
const SbCodecTable* sb_codec_table();

/// Its name, for dlsym.
inline constexpr const char kSbCodecEntryPoint[] = "sb_codec_table";

}  // extern "C"
