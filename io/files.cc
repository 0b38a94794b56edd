#include "io/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

#include "codec/codec.h"
#include "io/image_header.h"

namespace sb::io {

std::string ReadInputFile(const std::string& path, std::size_t max_bytes) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(st)) throw ConfigError(path + ": no such file");
  if (std::filesystem::is_directory(st)) throw ConfigError(path + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open file");
  // Read in pieces rather than trusting the size: a FIFO or /dev/stdin has none.
  std::string out;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    out.append(buf, static_cast<std::size_t>(in.gcount()));
    if (out.size() > max_bytes) {
      throw ConfigError(path + ": larger than " + std::to_string(max_bytes) +
                        " bytes, the limit for this input");
    }
  }
  if (in.bad()) throw ConfigError(path + ": read error");
  return out;
}

std::string WriteTarget(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_symlink(path, ec)) return path;
  const std::filesystem::path t = std::filesystem::weakly_canonical(path, ec);
  return ec ? path : t.string();
}

void CheckOutputPath(const std::string& option, const std::string& path,
                     const std::vector<std::string>& inputs, bool image) {
  if (path.empty()) return;
  const std::string what = option + " " + path + ": ";
  const std::filesystem::path target(WriteTarget(path));
  std::error_code ec;
  const auto st = std::filesystem::status(target, ec);
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    throw ConfigError(what + "exists and is not a regular file (refusing to replace it)");
  }
  const std::filesystem::path dir =
      target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
  if (!std::filesystem::is_directory(dir, ec)) {
    throw ConfigError(what + "folder '" + dir.string() + "' does not exist");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw ConfigError(what + "folder '" + dir.string() + "' is not writable");
  }
  for (const std::string& in : inputs) {
    if (!in.empty() && std::filesystem::equivalent(target, in, ec)) {
      throw ConfigError(what + "is also an input (" + in + "); refusing to overwrite it");
    }
  }
  if (image && !codec::HaveImageWriter(path)) {
    throw ConfigError(what + "no image writer for this extension (use .png or .jpg)");
  }
}

void CheckDistinctOutputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  std::vector<std::pair<std::string, std::filesystem::path>> seen;
  for (const auto& [option, path] : outputs) {
    if (path.empty()) continue;
    std::error_code ec;
    std::filesystem::path p = std::filesystem::weakly_canonical(WriteTarget(path), ec);
    if (ec) p = std::filesystem::absolute(path, ec);
    for (const auto& [prev_option, prev] : seen) {
      if (prev == p) throw ConfigError(option + " " + path + ": same file as " + prev_option);
    }
    seen.emplace_back(option, p);
  }
}

namespace {

std::string Errno() { return std::strerror(errno); }

// The mode open(2) with 0666 gives a new file: the umask read from /proc, since umask(2)
// can only be read by setting it, which races with other threads creating files.
mode_t NewFileMode() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("Umask:", 0) == 0) {
      return static_cast<mode_t>(0666 & ~std::strtoul(line.c_str() + 6, nullptr, 8));
    }
  }
  return 0644;
}

// mkstemps in the target's folder, keeping the extension (writers that pick the format
// from it still work): unique across threads and processes, unlike a pid-based name.
int MakeTemp(const std::string& path, std::string* tmp) {
  const std::filesystem::path p(WriteTarget(path));
  const std::string ext = p.extension().string();
  std::string name = (p.parent_path() / ("." + p.stem().string() + ".tmpXXXXXX" + ext)).string();
  const int fd = ::mkstemps(name.data(), static_cast<int>(ext.size()));
  if (fd < 0) {
    throw ConfigError(path + ": cannot create a temporary file beside it (" + Errno() + ")");
  }
  *tmp = name;
  return fd;
}

// After a rename the new directory entry is durable only once the folder is synced.
void SyncFolder(const std::filesystem::path& file) {
  const std::filesystem::path dir = file.parent_path().empty() ? "." : file.parent_path();
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;  // nothing to sync through; the rename itself succeeded
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

std::string TempPathFor(const std::string& path) {
  std::string tmp;
  ::close(MakeTemp(path, &tmp));
  return tmp;
}

void CommitTemp(const std::string& tmp, const std::string& path) {
  const std::string target = WriteTarget(path);
  // An existing target keeps its mode (mkstemp made the temporary 0600); a new one gets
  // what a plain open would have given it.
  struct stat st {};
  const mode_t mode = ::stat(target.c_str(), &st) == 0 ? (st.st_mode & 07777) : NewFileMode();
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  std::string why;
  if (fd < 0) {
    why = "cannot reopen the temporary: " + Errno();
  } else {
    if (::fchmod(fd, mode) != 0) why = "cannot set its mode: " + Errno();
    if (why.empty() && ::fsync(fd) != 0) why = "fsync failed: " + Errno();
    ::close(fd);
  }
  std::error_code ec;
  if (why.empty()) {
    std::filesystem::rename(tmp, target, ec);
    if (ec) why = "rename failed: " + ec.message();
  }
  if (!why.empty()) {
    std::filesystem::remove(tmp, ec);
    throw ConfigError(path + ": cannot write (" + why + ")");
  }
  SyncFolder(target);
}

namespace {

// The temp-and-rename path is for regular files only: a device, a FIFO or
// /dev/stdout would be replaced by a regular file.
void RefuseNonRegular(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    throw ConfigError(path + ": exists and is not a regular file (refusing to replace it)");
  }
}

}  // namespace

void WriteFileAtomic(const std::string& path, const std::string& contents) {
  RefuseNonRegular(path);
  std::string tmp;
  const int fd = MakeTemp(path, &tmp);
  const char* p = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? Errno() : "no progress";
      ::close(fd);
      ::unlink(tmp.c_str());
      throw ConfigError(path + ": write failed (" + why + ")");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  ::close(fd);
  CommitTemp(tmp, path);
}

void WriteImage(const std::string& path, const cv::Mat& img) {
  RefuseNonRegular(path);
  const std::string tmp = TempPathFor(path);
  bool ok = false;
  try {
    ok = codec::WriteImage(tmp, img);
  } catch (const codec::Error& e) {
    std::remove(tmp.c_str());
    throw ConfigError(path + ": cannot write image: " + e.reason());
  }
  if (!ok) {
    std::remove(tmp.c_str());
    throw ConfigError(path + ": cannot write image (unknown extension or unwritable folder)");
  }
  CommitTemp(tmp, path);
}

namespace {

// Sends stderr to /dev/null while alive (image decoding is single-threaded here).
class QuietStderr {
 public:
  QuietStderr() : saved_(::dup(2)) {
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, 2);
      ::close(null);
    }
  }
  ~QuietStderr() {
    if (saved_ >= 0) {
      ::dup2(saved_, 2);
      ::close(saved_);
    }
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_;
};

}  // namespace

cv::Mat ReadCameraImage(const std::string& path, cv::Size expected) {
  return DecodeCameraImage(ReadInputFile(path, kMaxImageBytes), path, expected);
}

cv::Mat DecodeCameraImage(const std::string& bytes, const std::string& path, cv::Size expected,
                          bool quiet) {
  if (bytes.empty()) throw ConfigError(path + ": not a readable PNG/JPEG image (empty file)");
  // The declared size first: the decoder would allocate it before reading a pixel.
  const ImageHeader h = ReadImageHeader(bytes, path);
  const std::string declared = std::to_string(h.width) + "x" + std::to_string(h.height);
  if (h.width > kMaxImageSide || h.height > kMaxImageSide) {
    throw ConfigError(path + ": image is " + declared + " (" + h.format + " header), over the " +
                      std::to_string(kMaxImageSide) + "x" + std::to_string(kMaxImageSide) +
                      " limit");
  }
  if (!expected.empty() && (h.width != expected.width || h.height != expected.height)) {
    throw ConfigError(path + ": image is " + declared + ", calibration is " +
                      std::to_string(expected.width) + "x" + std::to_string(expected.height));
  }
  cv::Mat img;
  try {
    // libpng and libjpeg print their own complaints on stderr; ours is the one line.
    std::optional<QuietStderr> silence;
    if (quiet) silence.emplace();
    img = codec::DecodeImage(bytes, path);
  } catch (const codec::Error& e) {
    throw ConfigError(path + ": cannot decode image: " + e.reason());
  }
  if (img.empty()) throw ConfigError(path + ": not a readable PNG/JPEG image");
  const auto describe = [&] { return std::to_string(img.cols) + "x" + std::to_string(img.rows); };
  if (img.depth() != CV_8U) {
    throw ConfigError(path + ": " + describe() + " image is not 8 bits per channel");
  }
  if (img.channels() == 1) throw ConfigError(path + ": grayscale image; expected colour");
  if (img.channels() == 4) {
    throw ConfigError(path + ": image has an alpha channel; expected plain RGB");
  }
  if (img.channels() != 3) throw ConfigError(path + ": image is not 3-channel colour");
  if (!expected.empty() && img.size() != expected) {
    throw ConfigError(path + ": image is " + describe() + ", calibration is " +
                      std::to_string(expected.width) + "x" + std::to_string(expected.height));
  }
  return img;
}

}  // namespace sb::io
