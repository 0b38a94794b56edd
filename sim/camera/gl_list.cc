#include "sim/camera/gl_list.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace sb::camera::gl {
namespace {

constexpr char kJobMagic[8] = {'S', 'B', 'G', 'L', 'J', 'O', 'B', '1'};
constexpr char kReplyMagic[8] = {'S', 'B', 'G', 'L', 'R', 'E', 'P', '1'};

template <typename T>
void Put(std::string* out, const T& v) {
  out->append(reinterpret_cast<const char*>(&v), sizeof(T));
}

/// Reads fixed-size values from a byte string, refusing to run past its end.
class Reader {
 public:
  explicit Reader(std::string_view b) : b_(b) {}
  template <typename T>
  T Get(const char* what) {
    if (b_.size() - pos_ < sizeof(T)) {
      throw std::invalid_argument(std::string("gl job: truncated at ") + what);
    }
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  void Magic(const char (&m)[8], const char* what) {
    if (b_.size() < 8 || std::memcmp(b_.data(), m, 8) != 0) {
      throw std::invalid_argument(std::string(what) + ": bad magic (not a soccerbench GL message)");
    }
    pos_ = 8;
  }
  std::size_t left() const { return b_.size() - pos_; }

 private:
  std::string_view b_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string EncodeJob(const Job& job) {
  std::string out(kJobMagic, 8);
  out.reserve(kJobHeaderBytes + job.calls.size() * kCallBytes);
  Put(&out, static_cast<std::int32_t>(job.width));
  Put(&out, static_cast<std::int32_t>(job.height));
  for (double v : job.projection) Put(&out, v);
  for (double v : job.modelview) Put(&out, v);
  for (float v : job.clear_rgba) Put(&out, v);
  Put(&out, static_cast<std::uint64_t>(job.calls.size()));
  for (const Call& c : job.calls) {
    Put(&out, static_cast<std::uint8_t>(c.op));
    Put(&out, c.x);
    Put(&out, c.y);
    Put(&out, c.z);
  }
  return out;
}

Job DecodeJob(std::string_view bytes) {
  Reader r(bytes);
  r.Magic(kJobMagic, "gl job");
  Job job;
  job.width = r.Get<std::int32_t>("width");
  job.height = r.Get<std::int32_t>("height");
  if (job.width < 1 || job.height < 1 || job.width > kMaxSide || job.height > kMaxSide) {
    throw std::invalid_argument("gl job: framebuffer " + std::to_string(job.width) + "x" +
                                std::to_string(job.height) + " outside 1.." +
                                std::to_string(kMaxSide));
  }
  for (double& v : job.projection) v = r.Get<double>("projection");
  for (double& v : job.modelview) v = r.Get<double>("modelview");
  for (float& v : job.clear_rgba) v = r.Get<float>("clear colour");
  const auto n = r.Get<std::uint64_t>("call count");
  if (n > kMaxCalls) {
    throw std::invalid_argument("gl job: " + std::to_string(n) + " calls, over the limit " +
                                std::to_string(kMaxCalls));
  }
  if (r.left() != n * kCallBytes) {
    throw std::invalid_argument("gl job: " + std::to_string(r.left()) + " bytes of calls for " +
                                std::to_string(n) + " calls (" + std::to_string(n * kCallBytes) +
                                " expected)");
  }
  job.calls.reserve(n);
  for (std::uint64_t i = 0; i < n; ++i) {
    Call c;
    const auto op = r.Get<std::uint8_t>("op");
    if (op > static_cast<std::uint8_t>(Op::kDepthFunc)) {
      throw std::invalid_argument("gl job: call " + std::to_string(i) + ": unknown op " +
                                  std::to_string(op));
    }
    c.op = static_cast<Op>(op);
    c.x = r.Get<double>("x");
    c.y = r.Get<double>("y");
    c.z = r.Get<double>("z");
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) {
      throw std::invalid_argument("gl job: call " + std::to_string(i) + ": non-finite argument");
    }
    const bool bad_arg =
        (c.op == Op::kBegin && !(c.x >= 0 && c.x <= double(Primitive::kPolygon))) ||
        (c.op == Op::kDepthFunc && !(c.x >= 0 && c.x <= double(DepthFunc::kLess))) ||
        (c.op == Op::kColor &&
         !(c.x >= 0 && c.x <= 255 && c.y >= 0 && c.y <= 255 && c.z >= 0 && c.z <= 255));
    if (bad_arg) {
      throw std::invalid_argument("gl job: call " + std::to_string(i) + ": argument out of range");
    }
    job.calls.push_back(c);
  }
  return job;
}

std::string EncodeReplyHeader(int status, std::uint64_t payload_bytes) {
  std::string out(kReplyMagic, 8);
  Put(&out, static_cast<std::int32_t>(status));
  Put(&out, payload_bytes);
  return out;
}

void DecodeReplyHeader(std::string_view header, int* status, std::uint64_t* payload_bytes) {
  if (header.size() != kReplyHeaderBytes) {
    throw std::invalid_argument("gl reply: truncated header (" + std::to_string(header.size()) +
                                " bytes)");
  }
  Reader r(header);
  r.Magic(kReplyMagic, "gl reply");
  *status = r.Get<std::int32_t>("status");
  *payload_bytes = r.Get<std::uint64_t>("payload size");
}

}  // namespace sb::camera::gl
