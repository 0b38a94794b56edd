#include "codec/codec.h"

#include <dlfcn.h>
#include <sys/stat.h>

#include <cstdlib>

#include "codec/module_abi.h"
#include "common/locations.h"

namespace sb::codec {

Error::Error(const std::string& file, const std::string& reason, const std::string& module)
    : std::runtime_error(file + ": " + reason + " (codec module " + module + ")"),
      reason_(reason) {}

namespace internal {
namespace {

constexpr const char kModuleName[] = "soccerbench-codec.so";

bool IsFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

}  // namespace

std::string FindModule() {
  if (const char* env = std::getenv("SOCCERBENCH_CODEC_MODULE"); env && *env) {
    if (!IsFile(env)) {
      throw std::runtime_error(std::string("codec: SOCCERBENCH_CODEC_MODULE=") + env +
                               " is not a file");
    }
    return env;
  }
  // The order is common/locations.h's.
  std::string tried;
  for (const std::string& p : HelperCandidates(kModuleName, SB_CODEC_MODULE_BUILD_PATH)) {
    if (IsFile(p)) return p;
    tried += (tried.empty() ? "" : ", ") + p;
  }
  throw std::runtime_error(std::string("codec: the image/video module ") + kModuleName +
                           " is not at " + (tried.empty() ? "(no executable path)" : tried) +
                           "; set SOCCERBENCH_CODEC_MODULE to its path");
}

const SbCodecTable* OpenModule(const std::string& path) {
  // RTLD_LOCAL: OpenCV's codec libraries stay out of the global symbol scope.
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = ::dlerror();
    throw std::runtime_error("codec: cannot load " + path + ": " + (why ? why : "dlopen failed"));
  }
  using Entry = const SbCodecTable* (*)();
  const auto entry = reinterpret_cast<Entry>(::dlsym(handle, kSbCodecEntryPoint));
  const SbCodecTable* table = entry ? entry() : nullptr;
  if (!table) {
    ::dlclose(handle);
    throw std::runtime_error("codec: " + path + " has no " + kSbCodecEntryPoint +
                             " (not a soccerbench codec module)");
  }
  if (table->version != kSbCodecAbiVersion || table->size != sizeof(SbCodecTable)) {
    const std::string got =
        std::to_string(table->version) + " (" + std::to_string(table->size) + " bytes)";
    ::dlclose(handle);
    throw std::runtime_error("codec: " + path + " has table version " + got +
                             ", this program needs " + std::to_string(kSbCodecAbiVersion) + " (" +
                             std::to_string(sizeof(SbCodecTable)) +
                             " bytes); it is from another build");
  }
  return table;  // never closed: frames and writers may live until exit
}

}  // namespace internal

namespace {

struct Module {
  const SbCodecTable* table = nullptr;
  std::string path;
  std::string error;  // why it could not be loaded (then table is null)
};

// Loaded once per process, on first use, whichever thread comes first (the
// function-local static is initialised thread-safely). The one global state of
// the codec: the module stays mapped until exit.
const Module& Loaded() {
  static const Module module = [] {
    Module m;
    try {
      m.path = internal::FindModule();
      m.table = internal::OpenModule(m.path);
    } catch (const std::runtime_error& e) {
      m.error = e.what();
    }
    return m;
  }();
  return module;
}

// The table, or std::runtime_error "file: why the module is missing".
const Module& Need(const std::string& file) {
  const Module& m = Loaded();
  if (!m.table) throw std::runtime_error(file + ": " + m.error);
  return m;
}

void Check(const char* error, const std::string& file) {
  if (error) throw Error(file, error, Loaded().path);
}

}  // namespace

cv::Mat DecodeImage(const std::string& bytes, const std::string& file) {
  const Module& m = Need(file);
  cv::Mat out;
  Check(m.table->decode_image(bytes.data(), bytes.size(), &out), file);
  return out;
}

bool WriteImage(const std::string& path, const cv::Mat& img) {
  const Module& m = Need(path);
  int ok = 0;
  Check(m.table->write_image(path.c_str(), &img, &ok), path);
  return ok != 0;
}

bool HaveImageWriter(const std::string& path) {
  const Module& m = Need(path);
  int ok = 0;
  Check(m.table->have_image_writer(path.c_str(), &ok), path);
  return ok != 0;
}

VideoWriter::~VideoWriter() {
  if (handle_) Loaded().table->writer_delete(handle_);
}

bool VideoWriter::Open(const std::string& path, int fourcc, double fps, cv::Size size,
                       bool is_color, Backend backend) {
  const Module& m = Need(path);
  path_ = path;
  if (!handle_) Check(m.table->writer_new(&handle_), path);
  int opened = 0;
  Check(m.table->writer_open(handle_, path.c_str(), static_cast<int>(backend), fourcc, fps,
                             size.width, size.height, is_color ? 1 : 0, &opened),
        path);
  return opened != 0;
}

bool VideoWriter::IsOpened() const {
  if (!handle_) return false;
  int opened = 0;
  Check(Loaded().table->writer_is_opened(handle_, &opened), path_);
  return opened != 0;
}

void VideoWriter::Write(const cv::Mat& frame) {
  if (handle_) Check(Loaded().table->writer_write(handle_, &frame), path_);
}

void VideoWriter::Release() {
  if (handle_) Check(Loaded().table->writer_release(handle_), path_);
}

VideoReader::~VideoReader() {
  if (handle_) Loaded().table->reader_delete(handle_);
}

bool VideoReader::Open(const std::string& path, Backend backend) {
  const Module& m = Need(path);
  path_ = path;
  if (!handle_) Check(m.table->reader_new(&handle_), path);
  int opened = 0;
  Check(m.table->reader_open(handle_, path.c_str(), static_cast<int>(backend), &opened), path);
  return opened != 0;
}

bool VideoReader::IsOpened() const {
  if (!handle_) return false;
  int opened = 0;
  Check(Loaded().table->reader_is_opened(handle_, &opened), path_);
  return opened != 0;
}

bool VideoReader::Read(cv::Mat* out) {
  if (!handle_) {
    out->release();  // as cv::VideoCapture::read on a closed capture
    return false;
  }
  int ok = 0;
  Check(Loaded().table->reader_read(handle_, out, &ok), path_);
  return ok != 0;
}

bool VideoReader::Grab() {
  if (!handle_) return false;
  int ok = 0;
  Check(Loaded().table->reader_grab(handle_, &ok), path_);
  return ok != 0;
}

double VideoReader::Get(VideoProp prop) const {
  if (!handle_) return 0.0;
  double v = 0.0;
  Check(Loaded().table->reader_get(handle_, static_cast<int>(prop), &v), path_);
  return v;
}

}  // namespace sb::codec
