#include "sim/camera/gl_client.h"

#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/locations.h"
#include "sim/camera/scene_cache.h"

extern char** environ;

namespace sb::camera::internal {
namespace {

constexpr int kChildFd = 3;          // where the child finds its end of the socket
constexpr int kSilenceMs = 120'000;  // a child silent this long is hung: killed

bool Executable(const std::string& p) { return !p.empty() && access(p.c_str(), X_OK) == 0; }

std::string Errno(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

/// Owns the parent's end of the socket and the child; kills and reaps a child that
/// is still running when an error leaves early.
class Child {
 public:
  explicit Child(const std::string& program) : program_(program) {
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
      throw std::runtime_error(Errno("camera: socketpair for the scene rasteriser"));
    }
    fd_ = sv[0];
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    // dup2 clears close-on-exec on the copy (POSIX, also when sv[1] == kChildFd).
    posix_spawn_file_actions_adddup2(&fa, sv[1], kChildFd);
    const std::string fd_arg = std::to_string(kChildFd);
    char* argv[] = {const_cast<char*>(program.c_str()), const_cast<char*>("--fd"),
                    const_cast<char*>(fd_arg.c_str()), nullptr};
    const int rc = posix_spawn(&pid_, program.c_str(), &fa, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    close(sv[1]);
    if (rc != 0) {
      close(fd_);
      pid_ = -1;
      throw std::runtime_error("camera: cannot start the scene rasteriser " + program + ": " +
                               std::strerror(rc));
    }
  }
  ~Child() {
    if (fd_ >= 0) close(fd_);
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  void Send(const std::string& bytes) {
    const char* p = bytes.data();
    std::size_t n = bytes.size();
    while (n > 0) {
      // MSG_NOSIGNAL: a child that died early is an error here, not a SIGPIPE.
      const ssize_t k = send(fd_, p, n, MSG_NOSIGNAL);
      if (k < 0) {
        if (errno == EINTR) continue;
        if (errno == EPIPE || errno == ECONNRESET) break;  // gone: Receive reports how
        Fail(Errno("sending the job"));
      }
      p += k;
      n -= static_cast<std::size_t>(k);
    }
    shutdown(fd_, SHUT_WR);  // end of the job
  }

  /// Reads exactly n bytes into p; false on end of file before them.
  bool Receive(char* p, std::size_t n) {
    while (n > 0) {
      pollfd pfd{fd_, POLLIN, 0};
      const int ready = poll(&pfd, 1, kSilenceMs);
      if (ready < 0 && errno == EINTR) continue;
      if (ready == 0) Fail("no answer for " + std::to_string(kSilenceMs / 1000) + " s: killed");
      if (ready < 0) Fail(Errno("poll"));
      const ssize_t k = recv(fd_, p, n, 0);
      if (k < 0 && errno == ECONNRESET) return false;  // it left without reading the job
      if (k < 0) {
        if (errno == EINTR) continue;
        Fail(Errno("reading the answer"));
      }
      if (k == 0) return false;
      p += k;
      n -= static_cast<std::size_t>(k);
    }
    return true;
  }

  /// Waits for the child; its exit status (128 + signal when it was killed).
  int Wait() {
    close(fd_);
    fd_ = -1;
    int st = 0;
    while (waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
  }

  pid_t pid() const { return pid_; }

  [[noreturn]] void Fail(const std::string& why) {
    throw std::runtime_error("camera: scene rasteriser " + program_ + ": " + why);
  }

 private:
  std::string program_;
  int fd_ = -1;
  pid_t pid_ = -1;
};

}  // namespace

std::string SceneHelperPath() {
  if (const char* env = std::getenv("SOCCERBENCH_SCENE_HELPER"); env && *env) {
    if (!Executable(env)) {
      throw std::runtime_error(std::string("camera: SOCCERBENCH_SCENE_HELPER=") + env +
                               " is not an executable file");
    }
    return env;
  }
  // The order is common/locations.h's.
  std::string tried;
  for (const std::string& p : HelperCandidates("soccerbench-scene", SB_SCENE_HELPER_BUILD_PATH)) {
    if (Executable(p)) return p;
    tried += (tried.empty() ? "" : ", ") + p;
  }
  throw std::runtime_error("camera: the scene rasteriser soccerbench-scene is not at " +
                           (tried.empty() ? std::string("(no executable path)") : tried) +
                           "; set SOCCERBENCH_SCENE_HELPER to its path");
}

cv::Mat RasteriseInChild(const gl::Job& job) {
  const std::string helper = SceneHelperPath();
  const std::string job_bytes = gl::EncodeJob(job);
  const std::optional<std::string> cache = SceneCacheDir();
  if (cache) {
    if (auto hit = LoadScene(*cache, job_bytes, helper, job.width, job.height)) return *hit;
  }
  Child child(helper);
  child.Send(job_bytes);
  std::string header(gl::kReplyHeaderBytes, '\0');
  if (!child.Receive(header.data(), header.size())) {
    const int st = child.Wait();
    child.Fail("ended (status " + std::to_string(st) + ") without an answer");
  }
  int status = 0;
  std::uint64_t bytes = 0;
  try {
    gl::DecodeReplyHeader(header, &status, &bytes);
  } catch (const std::invalid_argument& e) {
    child.Fail(e.what());
  }
  if (status != 0) {
    std::string msg(std::min<std::uint64_t>(bytes, 4096), '\0');
    child.Receive(msg.data(), msg.size());
    child.Wait();
    child.Fail(msg);
  }
  // Everything the child has mapped once it answers: what the cache entry depends on.
  const std::vector<FileId> deps = cache ? MappedFiles(child.pid()) : std::vector<FileId>{};
  cv::Mat rgba(job.height, job.width, CV_8UC4);
  const std::size_t expected = rgba.total() * rgba.elemSize();
  if (bytes != expected) {
    child.Fail(std::to_string(bytes) + " pixel bytes for " + std::to_string(expected));
  }
  if (!child.Receive(reinterpret_cast<char*>(rgba.data), expected)) {
    child.Fail("answer cut short");
  }
  if (const int st = child.Wait(); st != 0) {
    child.Fail("exited with status " + std::to_string(st) + " after answering");
  }
  // A cache that cannot be written is simply not used.
  if (cache) StoreScene(*cache, job_bytes, helper, deps, rgba);
  return rgba;
}

}  // namespace sb::camera::internal
