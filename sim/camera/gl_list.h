#pragma once
// A recorded list of the legacy GL 1.x calls that draw the static pitch, and its
// byte encoding. The static scene is rasterised by OSMesa in a short-lived child
// process (soccerbench-scene), so match processes never map libOSMesa and the
// ~50 MB of libLLVM it loads: the parent records the calls, the child replays them
// in the same order (so the picture is the one an in-process context gives) and
// sends the pixels back. No GL here: this header is shared by both sides.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sb::camera::gl {

enum class Op : std::uint8_t {
  kColor,      ///< glColor3ub(r, g, b), the bytes in x, y, z
  kBegin,      ///< glBegin(primitive), the primitive in x
  kVertex,     ///< glVertex3d(x, y, z)
  kEnd,        ///< glEnd()
  kDepthFunc,  ///< glDepthFunc(func), the function in x
};

/// glBegin primitives the scene uses.
enum class Primitive : std::uint8_t { kTriangles, kQuads, kQuadStrip, kPolygon };
/// glDepthFunc functions the scene uses.
enum class DepthFunc : std::uint8_t { kAlways, kLess };

/// One call. Vertices keep their doubles, so the replay is exact.
struct Call {
  Op op = Op::kEnd;
  double x = 0, y = 0, z = 0;
};

/// Everything the child needs: framebuffer size, the two matrices (column-major, as
/// glLoadMatrixd takes them), the clear colour, and the calls.
struct Job {
  int width = 0, height = 0;
  std::array<double, 16> projection{};
  std::array<double, 16> modelview{};
  std::array<float, 4> clear_rgba{};
  std::vector<Call> calls;

  void Color(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    calls.push_back({Op::kColor, double(r), double(g), double(b)});
  }
  void Begin(Primitive p) { calls.push_back({Op::kBegin, double(p), 0, 0}); }
  void Vertex(double x, double y, double z) { calls.push_back({Op::kVertex, x, y, z}); }
  void End() { calls.push_back({Op::kEnd, 0, 0, 0}); }
  void Depth(DepthFunc f) { calls.push_back({Op::kDepthFunc, double(f), 0, 0}); }
};

/// Largest framebuffer side and call count a job may have (checked on both sides
/// before anything is allocated).
constexpr int kMaxSide = 16384;
constexpr std::size_t kMaxCalls = 1u << 20;
/// Bytes of one encoded call (op byte, three doubles) and of the fixed part of a job
/// (magic, size, two matrices, clear colour, call count).
constexpr std::size_t kCallBytes = 1 + 3 * sizeof(double);
constexpr std::size_t kJobHeaderBytes = 8 + 2 * 4 + 32 * sizeof(double) + 4 * sizeof(float) + 8;
/// The largest job the child reads.
constexpr std::size_t kMaxJobBytes = kJobHeaderBytes + kMaxCalls * kCallBytes;

/// Job -> bytes (native byte order: both ends are this build on this machine).
std::string EncodeJob(const Job& job);
/// Bytes -> job; std::invalid_argument naming what is wrong (bad magic, sizes out
/// of range, truncated, an unknown op or primitive).
Job DecodeJob(std::string_view bytes);

/// The child's answer: a header, then the payload: on status 0, width x height x 4
/// RGBA bytes (rows bottom-up, as GL leaves them); otherwise an error message.
constexpr std::size_t kReplyHeaderBytes = 20;
std::string EncodeReplyHeader(int status, std::uint64_t payload_bytes);
/// Reads a header; std::invalid_argument when it is not one.
void DecodeReplyHeader(std::string_view header, int* status, std::uint64_t* payload_bytes);

}  // namespace sb::camera::gl
