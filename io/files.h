#pragma once
// Output files that are never half-written: a temporary beside the target,
// renamed into place once complete. Also the error type of every reader.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

namespace sb::io {

/// A configuration or input error; what() is "file:line: key: message".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads a whole input file of at most `max_bytes`; throws ConfigError "path: why" when it
/// is missing, a directory, unreadable or larger (the refusal names the limit).
std::string ReadInputFile(const std::string& path, std::size_t max_bytes);

/// Checks before a run starts that output `path`, given by `option`, can be written:
/// its folder exists and is writable, an existing target is a regular file (a symlink
/// is judged by what it points at), it is none of `inputs` (same file), and for an
/// image the extension has a writer. Throws ConfigError "option path: why".
void CheckOutputPath(const std::string& option, const std::string& path,
                     const std::vector<std::string>& inputs = {}, bool image = false);

/// Refuses two outputs of one run that are the same file: {option, path} pairs, empty
/// paths skipped. Throws ConfigError "option path: same file as option2".
void CheckDistinctOutputs(const std::vector<std::pair<std::string, std::string>>& outputs);

/// The file a write to `path` lands in: a symlink's target, else `path` itself. A
/// symlink is written through, never replaced by a regular file.
std::string WriteTarget(const std::string& path);

/// Creates an empty temporary file beside `path` (mkstemps: unique across threads and
/// processes) with the same extension, so writers that pick the format from the
/// extension still work, e.g. "dir/.frame.tmpa1B2c3.png", and returns its path. The
/// caller writes it, then CommitTemp()s it or removes it.
std::string TempPathFor(const std::string& path);

/// Makes the finished temporary `path`: gives it the existing target's mode (a new file
/// the umask's), fsyncs it, renames it over the target and fsyncs the folder. Throws
/// ConfigError (and removes the temporary) on failure.
void CommitTemp(const std::string& tmp, const std::string& path);

/// Writes `contents` to `path` atomically: a mkstemp temporary, then CommitTemp.
void WriteFileAtomic(const std::string& path, const std::string& contents);

/// The largest camera image file read (a 640x480 PNG is under 1 MB).
inline constexpr std::size_t kMaxImageBytes = std::size_t{64} << 20;

/// Reads a camera image for the vision pipeline: at most kMaxImageBytes, 8-bit
/// 3-channel colour (grayscale, alpha and 16-bit refused by name), of size `expected`
/// (any size when `expected` is empty).
/// Throws ConfigError "path: why".
cv::Mat ReadCameraImage(const std::string& path, cv::Size expected);

/// As ReadCameraImage, from the file's bytes; `path` names it in messages. `quiet`
/// silences stderr while decoding (libpng prints its own line; ours is the message),
/// which is not thread-safe: the fuzzer passes false to keep sanitizer reports.
cv::Mat DecodeCameraImage(const std::string& bytes, const std::string& path, cv::Size expected,
                          bool quiet = true);

/// Writes an image (PNG/JPEG by extension) atomically; throws ConfigError on failure.
void WriteImage(const std::string& path, const cv::Mat& img);

}  // namespace sb::io
