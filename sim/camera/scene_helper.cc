// soccerbench-scene: rasterises one recorded static-scene job (sim/camera/gl_list.h)
// with OSMesa and answers with the pixels. Started by the camera for each static
// scene it builds, so libOSMesa and libLLVM live only in this short-lived process.
//
//   soccerbench-scene --fd N     reads the job from fd N until end of file, writes the
//                                answer to fd N (a socket the parent holds)
#include <GL/osmesa.h>
// osmesa.h must come first: it pulls in GL/gl.h.
#include <GL/gl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/camera/gl_list.h"

namespace {

using sb::camera::gl::Job;
using sb::camera::gl::Op;

std::string ReadAll(int fd) {
  std::string in;
  char buf[65536];
  for (;;) {
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n == 0) return in;
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("reading the job: ") + std::strerror(errno));
    }
    in.append(buf, static_cast<std::size_t>(n));
    if (in.size() > sb::camera::gl::kMaxJobBytes) throw std::runtime_error("job too large");
  }
}

void WriteAll(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t k = write(fd, p, n);
    if (k < 0) {
      if (errno == EINTR) continue;
      std::fprintf(stderr, "soccerbench-scene: writing the answer: %s\n", std::strerror(errno));
      std::exit(1);
    }
    p += k;
    n -= static_cast<std::size_t>(k);
  }
}

GLenum Primitive(double p) {
  switch (static_cast<sb::camera::gl::Primitive>(static_cast<int>(p))) {
    case sb::camera::gl::Primitive::kTriangles:
      return GL_TRIANGLES;
    case sb::camera::gl::Primitive::kQuads:
      return GL_QUADS;
    case sb::camera::gl::Primitive::kQuadStrip:
      return GL_QUAD_STRIP;
    case sb::camera::gl::Primitive::kPolygon:
      return GL_POLYGON;
  }
  throw std::invalid_argument("unknown primitive");
}

/// Replays the job into `rgba` (width x height x 4, rows bottom-up).
void Rasterise(const Job& job, std::vector<unsigned char>* rgba) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx) throw std::runtime_error("OSMesaCreateContextExt failed");
  if (!OSMesaMakeCurrent(ctx, rgba->data(), GL_UNSIGNED_BYTE, job.width, job.height)) {
    OSMesaDestroyContext(ctx);
    throw std::runtime_error("OSMesaMakeCurrent failed for " + std::to_string(job.width) + "x" +
                             std::to_string(job.height));
  }
  glViewport(0, 0, job.width, job.height);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(job.projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(job.modelview.data());
  glClearColor(job.clear_rgba[0], job.clear_rgba[1], job.clear_rgba[2], job.clear_rgba[3]);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glShadeModel(GL_FLAT);
  for (const auto& c : job.calls) {
    switch (c.op) {
      case Op::kColor:
        glColor3ub(static_cast<GLubyte>(c.x), static_cast<GLubyte>(c.y), static_cast<GLubyte>(c.z));
        break;
      case Op::kBegin:
        glBegin(Primitive(c.x));
        break;
      case Op::kVertex:
        glVertex3d(c.x, c.y, c.z);
        break;
      case Op::kEnd:
        glEnd();
        break;
      case Op::kDepthFunc:
        glDepthFunc(c.x == double(sb::camera::gl::DepthFunc::kAlways) ? GL_ALWAYS : GL_LESS);
        break;
    }
  }
  glFinish();
  const bool gl_error = glGetError() != GL_NO_ERROR;
  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(ctx);
  if (gl_error) throw std::runtime_error("GL error in the static scene");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 || std::strcmp(argv[1], "--fd") != 0) {
    std::fprintf(
        stderr, "usage: soccerbench-scene --fd N (started by soccerbench's camera, not by hand)\n");
    return 2;
  }
  char* end = nullptr;
  const long fd = std::strtol(argv[2], &end, 10);
  if (*end != '\0' || fd < 0 || fd > 1024) {
    std::fprintf(stderr, "soccerbench-scene: bad --fd %s\n", argv[2]);
    return 2;
  }
  const int io = static_cast<int>(fd);
  try {
    const Job job = sb::camera::gl::DecodeJob(ReadAll(io));
    std::vector<unsigned char> rgba(static_cast<std::size_t>(job.width) * job.height * 4);
    Rasterise(job, &rgba);
    const std::string h = sb::camera::gl::EncodeReplyHeader(0, rgba.size());
    WriteAll(io, h.data(), h.size());
    WriteAll(io, reinterpret_cast<const char*>(rgba.data()), rgba.size());
    return 0;
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    const std::string h = sb::camera::gl::EncodeReplyHeader(1, msg.size());
    WriteAll(io, h.data(), h.size());
    WriteAll(io, msg.data(), msg.size());
    return 1;
  }
}
