// soccerbench-codec.so: the only code that calls imgcodecs and videoio. Loaded by
// codec.cc on first use; every function catches what OpenCV throws and returns
// its message, since an exception must not unwind through the C table.

#include <exception>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "codec/codec.h"
#include "codec/module_abi.h"

struct SbCodecWriter {
  cv::VideoWriter writer;
};

struct SbCodecReader {
  cv::VideoCapture capture;
};

namespace {

// The last message of this thread; the front end copies it before its next call.
thread_local std::string last_error;

// Runs `f`, turning any exception into the message returned to the front end.
// The decoder's is OpenCV's bare text (no source location), as the one-line input
// errors print it; the writers' are what() in full, as they were before the split.
template <typename F>
const char* Guard(F&& f, bool bare = false) noexcept {
  try {
    f();
    return nullptr;
  } catch (const cv::Exception& e) {
    last_error = bare ? e.err : e.what();
  } catch (const std::exception& e) {
    last_error = e.what();
  } catch (...) {  // at a C boundary: report, never unwind through it
    last_error = "unknown exception";
  }
  return last_error.c_str();
}

int Api(int backend) {
  return backend == static_cast<int>(sb::codec::Backend::kFfmpeg) ? cv::CAP_FFMPEG : cv::CAP_ANY;
}

int Prop(int prop) {
  switch (static_cast<sb::codec::VideoProp>(prop)) {
    case sb::codec::VideoProp::kFps:
      return cv::CAP_PROP_FPS;
    case sb::codec::VideoProp::kFrameCount:
      return cv::CAP_PROP_FRAME_COUNT;
  }
  return -1;  // VideoCapture::get answers 0 for an unknown property
}

const char* DecodeImage(const char* bytes, std::size_t n, cv::Mat* out) {
  return Guard(
      [&] {
        const cv::Mat raw(1, static_cast<int>(n), CV_8U, const_cast<char*>(bytes));
        *out = cv::imdecode(raw, cv::IMREAD_UNCHANGED);
      },
      /*bare=*/true);
}

const char* WriteImage(const char* path, const cv::Mat* img, int* ok) {
  return Guard([&] { *ok = cv::imwrite(path, *img); });
}

const char* HaveImageWriter(const char* path, int* ok) {
  return Guard([&] { *ok = cv::haveImageWriter(path); });
}

const char* WriterNew(SbCodecWriter** out) {
  return Guard([&] { *out = new SbCodecWriter; });
}

const char* WriterOpen(SbCodecWriter* w, const char* path, int backend, int fourcc, double fps,
                       int width, int height, int is_color, int* opened) {
  return Guard([&] {
    *opened =
        w->writer.open(path, Api(backend), fourcc, fps, cv::Size(width, height), is_color != 0);
  });
}

const char* WriterIsOpened(SbCodecWriter* w, int* opened) {
  return Guard([&] { *opened = w->writer.isOpened(); });
}

const char* WriterWrite(SbCodecWriter* w, const cv::Mat* img) {
  return Guard([&] { w->writer.write(*img); });
}

const char* WriterRelease(SbCodecWriter* w) {
  return Guard([&] { w->writer.release(); });
}

void WriterDelete(SbCodecWriter* w) {
  Guard([&] { delete w; });
}

const char* ReaderNew(SbCodecReader** out) {
  return Guard([&] { *out = new SbCodecReader; });
}

const char* ReaderOpen(SbCodecReader* r, const char* path, int backend, int* opened) {
  return Guard([&] { *opened = r->capture.open(path, Api(backend)); });
}

const char* ReaderIsOpened(SbCodecReader* r, int* opened) {
  return Guard([&] { *opened = r->capture.isOpened(); });
}

const char* ReaderRead(SbCodecReader* r, cv::Mat* out, int* ok) {
  return Guard([&] { *ok = r->capture.read(*out); });
}

const char* ReaderGrab(SbCodecReader* r, int* ok) {
  return Guard([&] { *ok = r->capture.grab(); });
}

const char* ReaderGet(SbCodecReader* r, int prop, double* value) {
  return Guard([&] {
    const int id = Prop(prop);
    *value = id < 0 ? 0.0 : r->capture.get(id);
  });
}

void ReaderDelete(SbCodecReader* r) {
  Guard([&] { delete r; });
}

constexpr SbCodecTable kTable{
    .version = kSbCodecAbiVersion,
    .size = sizeof(SbCodecTable),
    .decode_image = DecodeImage,
    .write_image = WriteImage,
    .have_image_writer = HaveImageWriter,
    .writer_new = WriterNew,
    .writer_open = WriterOpen,
    .writer_is_opened = WriterIsOpened,
    .writer_write = WriterWrite,
    .writer_release = WriterRelease,
    .writer_delete = WriterDelete,
    .reader_new = ReaderNew,
    .reader_open = ReaderOpen,
    .reader_is_opened = ReaderIsOpened,
    .reader_read = ReaderRead,
    .reader_grab = ReaderGrab,
    .reader_get = ReaderGet,
    .reader_delete = ReaderDelete,
};

}  // namespace

extern "C" __attribute__((visibility("default"))) const SbCodecTable* sb_codec_table() {
  return &kTable;
}
