#pragma once
// Output files that are never half-written: a temporary beside the target,
// renamed into place once complete. Also the error type of every reader.

#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

namespace sb::io {

/// A configuration or input error; what() is "file:line: key: message".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A temporary path beside `path` with the same extension (so writers that
/// pick the format from the extension still work), e.g. "dir/.frame.tmp1234.png".
std::string TempPathFor(const std::string& path);

/// Renames the finished temporary onto `path`; throws ConfigError on failure.
void CommitTemp(const std::string& tmp, const std::string& path);

/// Writes `contents` to `path` atomically (temporary file, then rename).
void WriteFileAtomic(const std::string& path, const std::string& contents);

/// Writes an image (PNG/JPEG by extension) atomically; throws ConfigError on failure.
void WriteImage(const std::string& path, const cv::Mat& img);

}  // namespace sb::io
