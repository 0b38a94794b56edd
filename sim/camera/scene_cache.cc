#include "sim/camera/scene_cache.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string_view>
#include <system_error>

#include "common/hash.h"

extern char** environ;

namespace sb::camera::internal {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kMagic = "SBSCENE1";
// Bounds on what an entry may declare, checked before anything is allocated.
constexpr std::uint64_t kMaxDeps = 4096;
constexpr std::uint64_t kMaxPathBytes = 4096;

/// The environment variables that steer Mesa's software rasteriser, sorted.
std::string MesaEnvironment() {
  std::vector<std::string> vars;
  for (char** e = environ; e && *e; ++e) {
    const std::string_view v(*e);
    for (const std::string_view p : {"MESA_", "GALLIUM_", "LP_", "LIBGL_", "OSMESA", "DRAW_"}) {
      if (v.substr(0, p.size()) == p) {
        vars.emplace_back(v);
        break;
      }
    }
  }
  std::sort(vars.begin(), vars.end());
  std::string out;
  for (const std::string& v : vars) out += v + '\n';
  return out;
}

std::string EntryPath(const std::string& dir, const std::string& job_bytes,
                      const std::string& helper) {
  Fnv1a h;
  h.Add(job_bytes);
  h.Add(std::string_view("\0", 1));
  h.Add(helper);
  char name[40];
  std::snprintf(name, sizeof name, "scene-%016llx.bin", static_cast<unsigned long long>(h.value()));
  return (fs::path(dir) / name).string();
}

std::uint64_t PixelSum(const cv::Mat& m) {
  Fnv1a h;
  h.Add(std::string_view(reinterpret_cast<const char*>(m.data), m.total() * m.elemSize()));
  return h.value();
}

class Writer {
 public:
  void U64(std::uint64_t v) { out_.append(reinterpret_cast<const char*>(&v), sizeof v); }
  void Str(std::string_view s) {
    U64(s.size());
    out_.append(s);
  }
  void Raw(std::string_view s) { out_.append(s); }
  const std::string& bytes() const { return out_; }

 private:
  std::string out_;
};

/// Reads what a Writer wrote; every read is bounds-checked (a damaged entry is a miss).
class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  bool U64(std::uint64_t* v) {
    if (in_.size() - pos_ < sizeof *v) return false;
    std::memcpy(v, in_.data() + pos_, sizeof *v);
    pos_ += sizeof *v;
    return true;
  }
  bool Str(std::string_view* s, std::uint64_t max) {
    std::uint64_t n = 0;
    if (!U64(&n) || n > max || in_.size() - pos_ < n) return false;
    *s = in_.substr(pos_, n);
    pos_ += n;
    return true;
  }
  bool Raw(std::string_view* s, std::size_t n) {
    if (in_.size() - pos_ < n) return false;
    *s = in_.substr(pos_, n);
    pos_ += n;
    return true;
  }
  bool done() const { return pos_ == in_.size(); }

 private:
  std::string_view in_;
  std::size_t pos_ = 0;
};

void Prune(const std::string& dir) {
  std::error_code ec;
  std::vector<std::pair<fs::file_time_type, fs::path>> entries;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("scene-", 0) != 0 || e.path().extension() != ".bin") continue;
    entries.emplace_back(e.last_write_time(ec), e.path());
  }
  if (entries.size() <= static_cast<std::size_t>(kMaxSceneEntries)) return;
  std::sort(entries.begin(), entries.end());
  for (std::size_t i = 0; i + kMaxSceneEntries < entries.size(); ++i)
    fs::remove(entries[i].second, ec);
}

}  // namespace

std::optional<std::string> SceneCacheDir() {
  if (const char* d = std::getenv("SOCCERBENCH_CACHE_DIR"); d && *d) {
    if (std::string_view(d) == "off") return std::nullopt;
    return std::string(d);
  }
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) {
    return (fs::path(x) / "soccerbench").string();
  }
  if (const char* h = std::getenv("HOME"); h && *h) {
    return (fs::path(h) / ".cache" / "soccerbench").string();
  }
  return std::nullopt;
}

std::optional<FileId> Identify(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
  FileId id;
  id.path = path;
  id.dev = static_cast<std::uint64_t>(st.st_dev);
  id.ino = static_cast<std::uint64_t>(st.st_ino);
  id.size = static_cast<std::uint64_t>(st.st_size);
  id.mtime_ns = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1'000'000'000 + st.st_mtim.tv_nsec;
  return id;
}

std::vector<FileId> MappedFiles(int pid) {
  std::ifstream maps("/proc/" + std::to_string(pid) + "/maps");
  std::vector<std::string> paths;
  std::string line;
  while (std::getline(maps, line)) {
    // address perms offset dev inode [path]; the path starts at the first '/'.
    const std::size_t slash = line.find('/');
    if (slash == std::string::npos) continue;
    const std::string path = line.substr(slash);
    // Devices, shared memory and anonymous files are state of this run, not inputs.
    // Mesa's own shader cache changes as it is used and never changes a picture.
    if (path.rfind("/dev/", 0) == 0 || path.rfind("/memfd:", 0) == 0 ||
        path.rfind("/SYSV", 0) == 0 || path.find("/mesa_shader_cache/") != std::string::npos) {
      continue;
    }
    if (path.size() > 10 && path.compare(path.size() - 10, 10, " (deleted)") == 0) continue;
    paths.push_back(path);
  }
  std::sort(paths.begin(), paths.end());
  paths.erase(std::unique(paths.begin(), paths.end()), paths.end());
  std::vector<FileId> out;
  for (const std::string& p : paths) {
    if (auto id = Identify(p)) out.push_back(*id);
  }
  return out;
}

std::optional<cv::Mat> LoadScene(const std::string& dir, const std::string& job_bytes,
                                 const std::string& helper, int width, int height) {
  std::ifstream in(EntryPath(dir, job_bytes, helper), std::ios::binary);
  if (!in) return std::nullopt;
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Reader r(bytes);
  std::string_view magic, job, prog, env;
  if (!r.Raw(&magic, kMagic.size()) || magic != kMagic) return std::nullopt;
  if (!r.Str(&job, job_bytes.size()) || job != job_bytes) return std::nullopt;
  if (!r.Str(&prog, kMaxPathBytes) || prog != helper) return std::nullopt;
  if (!r.Str(&env, 1 << 20) || env != MesaEnvironment()) return std::nullopt;
  std::uint64_t ndeps = 0;
  if (!r.U64(&ndeps) || ndeps == 0 || ndeps > kMaxDeps) return std::nullopt;
  for (std::uint64_t i = 0; i < ndeps; ++i) {
    std::string_view path;
    FileId want;
    if (!r.Str(&path, kMaxPathBytes) || !r.U64(&want.dev) || !r.U64(&want.ino) ||
        !r.U64(&want.size)) {
      return std::nullopt;
    }
    std::uint64_t mt = 0;
    if (!r.U64(&mt)) return std::nullopt;
    want.path = std::string(path);
    want.mtime_ns = static_cast<std::int64_t>(mt);
    const std::optional<FileId> now = Identify(want.path);
    if (!now || !(*now == want)) return std::nullopt;  // a library or the program changed
  }
  std::uint64_t w = 0, h = 0, sum = 0;
  if (!r.U64(&w) || !r.U64(&h) || w != static_cast<std::uint64_t>(width) ||
      h != static_cast<std::uint64_t>(height)) {
    return std::nullopt;
  }
  cv::Mat rgba(height, width, CV_8UC4);
  std::string_view px;
  if (!r.Raw(&px, rgba.total() * rgba.elemSize()) || !r.U64(&sum) || !r.done()) return std::nullopt;
  std::memcpy(rgba.data, px.data(), px.size());
  if (PixelSum(rgba) != sum) return std::nullopt;
  return rgba;
}

bool StoreScene(const std::string& dir, const std::string& job_bytes, const std::string& helper,
                const std::vector<FileId>& deps, const cv::Mat& rgba) {
  if (deps.empty() || !rgba.isContinuous() || rgba.type() != CV_8UC4) return false;
  Writer w;
  w.Raw(kMagic);
  w.Str(job_bytes);
  w.Str(helper);
  w.Str(MesaEnvironment());
  w.U64(deps.size());
  for (const FileId& d : deps) {
    w.Str(d.path);
    w.U64(d.dev);
    w.U64(d.ino);
    w.U64(d.size);
    w.U64(static_cast<std::uint64_t>(d.mtime_ns));
  }
  w.U64(static_cast<std::uint64_t>(rgba.cols));
  w.U64(static_cast<std::uint64_t>(rgba.rows));
  w.Raw(std::string_view(reinterpret_cast<const char*>(rgba.data), rgba.total() * rgba.elemSize()));
  w.U64(PixelSum(rgba));
  std::error_code ec;
  fs::create_directories(dir, ec);
  const std::string path = EntryPath(dir, job_bytes, helper);
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(w.bytes().data(), static_cast<std::streamsize>(w.bytes().size()));
    out.flush();
    if (!out) {
      fs::remove(tmp, ec);
      return false;
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return false;
  }
  Prune(dir);
  return true;
}

}  // namespace sb::camera::internal
