#pragma once
// Internal to sb::camera: a disk cache of the scene rasteriser's answers, so a
// process that builds a static scene seen before needs no child process (about
// 0.2 s of a vision match's set-up on one core).
//
// An entry is only ever the child's own answer to the same job, and is used only
// while nothing that made it has changed: the job bytes (compared whole), the
// rasteriser's path, the identity (device, inode, size, mtime) of every file the
// child had mapped when it answered (its program, libOSMesa, libLLVM, libc, ...),
// and the Mesa/Gallium/llvmpipe environment variables. Anything else is a miss.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace sb::camera::internal {

/// A file as the cache checks it.
struct FileId {
  std::string path;
  std::uint64_t dev = 0, ino = 0, size = 0;
  std::int64_t mtime_ns = 0;
  bool operator==(const FileId&) const = default;
};

/// The cache folder: $SOCCERBENCH_CACHE_DIR ("off": no cache), else
/// $XDG_CACHE_HOME/soccerbench, else $HOME/.cache/soccerbench; none without either.
std::optional<std::string> SceneCacheDir();

/// Every regular file process `pid` has mapped (from /proc/PID/maps), sorted.
std::vector<FileId> MappedFiles(int pid);

/// The current identity of `path` (nullopt when it cannot be stat'ed).
std::optional<FileId> Identify(const std::string& path);

/// The cached answer to `job_bytes` from rasteriser `helper`, or nullopt on a
/// miss (no entry, another job, a changed file or environment, a damaged entry).
std::optional<cv::Mat> LoadScene(const std::string& dir, const std::string& job_bytes,
                                 const std::string& helper, int width, int height);

/// Stores an answer (temporary file, then rename; keeps the newest kMaxEntries
/// entries). Returns false, and leaves nothing behind, when it cannot write.
bool StoreScene(const std::string& dir, const std::string& job_bytes, const std::string& helper,
                const std::vector<FileId>& deps, const cv::Mat& rgba);

/// Entries kept in the folder (each 1-20 MB).
constexpr int kMaxSceneEntries = 16;

}  // namespace sb::camera::internal
