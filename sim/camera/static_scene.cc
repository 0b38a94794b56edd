// The static pitch rasterised once with OSMesa (llvmpipe, legacy GL 1.x
// calls): floor, painted lines, and the walls, goals and corner triangles as
// 3-D boxes so a tilted camera sees their sides.

#include <GL/osmesa.h>
// osmesa.h must come first: it pulls in GL/gl.h.
#include <GL/gl.h>

#include <cmath>
#include <mutex>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "common/angle.h"
#include "sim/camera/camera_geometry.h"

namespace sb::camera::internal {
namespace {

void Color(const cv::Vec3b& bgr, double shade = 1.0) {
  auto c = [&](int i) {
    return static_cast<GLubyte>(std::lround(std::min(255.0, bgr[i] * shade)));
  };
  glColor3ub(c(2), c(1), c(0));
}

/// Floor quad of a painted segment a-b, width w, ends extended by w/2.
void Segment(double ax, double ay, double bx, double by, double w) {
  const double len = std::hypot(bx - ax, by - ay);
  const double ux = (bx - ax) / len, uy = (by - ay) / len;
  const double nx = -uy * 0.5 * w, ny = ux * 0.5 * w;
  ax -= ux * 0.5 * w;
  ay -= uy * 0.5 * w;
  bx += ux * 0.5 * w;
  by += uy * 0.5 * w;
  glBegin(GL_QUADS);
  glVertex3d(ax + nx, ay + ny, 0);
  glVertex3d(ax - nx, ay - ny, 0);
  glVertex3d(bx - nx, by - ny, 0);
  glVertex3d(bx + nx, by + ny, 0);
  glEnd();
}

/// Axis-aligned box [x0,x1] x [y0,y1] x [0,h]: sides shaded by their direction.
void Box(double x0, double x1, double y0, double y1, double h, const Palette& p) {
  Color(p.wall_top);
  glBegin(GL_QUADS);
  glVertex3d(x0, y0, h);
  glVertex3d(x1, y0, h);
  glVertex3d(x1, y1, h);
  glVertex3d(x0, y1, h);
  glEnd();
  Color(p.wall, 0.8);  // faces towards -x / +x
  glBegin(GL_QUADS);
  glVertex3d(x0, y0, 0);
  glVertex3d(x0, y1, 0);
  glVertex3d(x0, y1, h);
  glVertex3d(x0, y0, h);
  glVertex3d(x1, y0, 0);
  glVertex3d(x1, y1, 0);
  glVertex3d(x1, y1, h);
  glVertex3d(x1, y0, h);
  glEnd();
  Color(p.wall, 1.0);  // faces towards -y / +y
  glBegin(GL_QUADS);
  glVertex3d(x0, y0, 0);
  glVertex3d(x1, y0, 0);
  glVertex3d(x1, y0, h);
  glVertex3d(x0, y0, h);
  glVertex3d(x0, y1, 0);
  glVertex3d(x1, y1, 0);
  glVertex3d(x1, y1, h);
  glVertex3d(x0, y1, h);
  glEnd();
}

/// Corner triangle prism with right-angle vertex (cx, cy) and legs along -sx, -sy.
void CornerTriangle(double cx, double cy, double sx, double sy, double c, double h,
                    const Palette& p) {
  const double ax = cx - sx * c, ay = cy;  // on the side wall
  const double bx = cx, by = cy - sy * c;  // on the goal-line wall
  Color(p.wall_top);
  glBegin(GL_TRIANGLES);
  glVertex3d(cx, cy, h);
  glVertex3d(ax, ay, h);
  glVertex3d(bx, by, h);
  glEnd();
  Color(p.wall, 0.9);  // the hypotenuse face, towards the pitch
  glBegin(GL_QUADS);
  glVertex3d(ax, ay, 0);
  glVertex3d(bx, by, 0);
  glVertex3d(bx, by, h);
  glVertex3d(ax, ay, h);
  glEnd();
}

void DrawScene(const CameraConfig& cfg) {
  const FieldGeometry& f = cfg.field;
  const Palette& p = cfg.palette;
  const double hl = f.HalfLength(), hw = f.HalfWidth(), hg = f.HalfGoal();
  const double c = f.corner_m, t = f.wall_thickness_m, h = f.wall_height_m;
  const double d = f.goal_depth_m, w = f.line_width_m;

  // Floor layers in painter's order; depth is written so the walls occlude them.
  glDepthFunc(GL_ALWAYS);
  Color(p.field);
  glBegin(GL_POLYGON);  // the playable area minus the corner triangles (convex octagon)
  glVertex3d(-hl + c, -hw, 0);
  glVertex3d(hl - c, -hw, 0);
  glVertex3d(hl, -hw + c, 0);
  glVertex3d(hl, hw - c, 0);
  glVertex3d(hl - c, hw, 0);
  glVertex3d(-hl + c, hw, 0);
  glVertex3d(-hl, hw - c, 0);
  glVertex3d(-hl, -hw + c, 0);
  glEnd();
  glBegin(GL_QUADS);  // goal floors
  for (double sx : {-1.0, 1.0}) {
    glVertex3d(sx * hl, -hg, 0);
    glVertex3d(sx * (hl + d), -hg, 0);
    glVertex3d(sx * (hl + d), hg, 0);
    glVertex3d(sx * hl, hg, 0);
  }
  glEnd();

  Color(p.line);
  // Borders just inside the walls, centre line, goal lines and goal areas
  // (centred on their nominal coordinates so landmarks are line centres).
  for (double sy : {-1.0, 1.0})
    Segment(-hl + c, sy * (hw - 0.5 * w), hl - c, sy * (hw - 0.5 * w), w);
  Segment(0, -hw + 0.5 * w, 0, hw - 0.5 * w, w);
  const double ad = f.goal_area_depth_m, aw = 0.5 * f.goal_area_width_m;
  for (double sx : {-1.0, 1.0}) {
    Segment(sx * (hl - 0.5 * w), -hw + c, sx * (hl - 0.5 * w), hw - c, w);
    Segment(sx * (hl - ad), -aw, sx * (hl - ad), aw, w);
    Segment(sx * hl, -aw, sx * (hl - ad), -aw, w);
    Segment(sx * hl, aw, sx * (hl - ad), aw, w);
  }
  const int kSeg = 128;
  const double r = f.center_circle_radius_m;
  glBegin(GL_QUAD_STRIP);
  for (int k = 0; k <= kSeg; ++k) {
    const double a = 2.0 * kPi * k / kSeg;
    glVertex3d((r - 0.5 * w) * std::cos(a), (r - 0.5 * w) * std::sin(a), 0);
    glVertex3d((r + 0.5 * w) * std::cos(a), (r + 0.5 * w) * std::sin(a), 0);
  }
  glEnd();

  // 3-D walls: side walls, goal-line walls beside the mouths, goal boxes, corners.
  glDepthFunc(GL_LESS);
  for (double sy : {-1.0, 1.0}) {
    Box(-hl - t, hl + t, sy > 0 ? hw : -hw - t, sy > 0 ? hw + t : -hw, h, p);
  }
  for (double sx : {-1.0, 1.0}) {
    const double x0 = sx > 0 ? hl : -hl - t, x1 = sx > 0 ? hl + t : -hl;
    Box(x0, x1, hg, hw, h, p);
    Box(x0, x1, -hw, -hg, h, p);
    const double gx0 = sx > 0 ? hl : -hl - d - t, gx1 = sx > 0 ? hl + d + t : -hl;
    Box(gx0, gx1, hg, hg + t, h, p);  // goal side walls
    Box(gx0, gx1, -hg - t, -hg, h, p);
    const double bx0 = sx > 0 ? hl + d : -hl - d - t, bx1 = sx > 0 ? hl + d + t : -hl - d;
    Box(bx0, bx1, -hg - t, hg + t, h, p);  // goal back wall
    for (double sy : {-1.0, 1.0}) CornerTriangle(sx * hl, sy * hw, sx, sy, c, h, p);
  }
}

/// RAII for one OSMesa context drawing into `rgba` (w x h x 4 bytes, rows
/// bottom-up); restores "no current context" on exit.
class MesaContext {
 public:
  MesaContext(unsigned char* rgba, int w, int h) {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!ctx_) throw std::runtime_error("camera: OSMesaCreateContextExt failed");
    if (!OSMesaMakeCurrent(ctx_, rgba, GL_UNSIGNED_BYTE, w, h)) {
      OSMesaDestroyContext(ctx_);
      throw std::runtime_error("camera: OSMesaMakeCurrent failed for " + std::to_string(w) + "x" +
                               std::to_string(h));
    }
  }
  ~MesaContext() {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx_);
  }
  MesaContext(const MesaContext&) = delete;
  MesaContext& operator=(const MesaContext&) = delete;

 private:
  OSMesaContext ctx_ = nullptr;
};

}  // namespace

cv::Mat RenderStaticScene(const CameraConfig& config, const CameraGeometry& geom, cv::Size size,
                          double f, double cx, double cy, int ss) {
  const int wb = size.width * ss, hb = size.height * ss;
  cv::Mat rgba(hb, wb, CV_8UC4);
  {
    // Only the GL part is serialised: two contexts made current from two threads
    // at once is not safe with every Mesa build. The lock guards the library's
    // process-wide state, which is why it is a static here and nowhere else.
    static std::mutex gl_mutex;
    std::lock_guard<std::mutex> lock(gl_mutex);
    // GL draws straight into rgba (no second frame-sized buffer to read back from).
    MesaContext mesa(rgba.data, wb, hb);
    glViewport(0, 0, wb, hb);
    // Projection: pixel u = fb x/z + cxb (OpenCV convention) lands on GL window
    // x = u + 0.5; v is flipped because GL rows go bottom-up.
    const double fb = f * ss, cxb = (cx + 0.5) * ss - 0.5, cyb = (cy + 0.5) * ss - 0.5;
    const double n = 0.05, fa = 50.0;
    GLdouble proj[16] = {0};  // column-major
    proj[0] = 2.0 * fb / wb;
    proj[8] = -(2.0 * (cxb + 0.5) / wb - 1.0);
    proj[5] = 2.0 * fb / hb;
    proj[9] = -(1.0 - 2.0 * (cyb + 0.5) / hb);
    proj[10] = -(fa + n) / (fa - n);
    proj[14] = -2.0 * fa * n / (fa - n);
    proj[11] = -1.0;
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(proj);
    // Modelview: eye = S R^T (X - c), S = diag(1, -1, -1) (camera y down, z forward -> GL).
    GLdouble mv[16] = {0};
    const double s[3] = {1, -1, -1};
    for (int i = 0; i < 3; ++i) {
      double tr = 0;
      for (int j = 0; j < 3; ++j) {
        const double m = s[i] * geom.r[j][i];  // (S R^T)[i][j]
        mv[j * 4 + i] = m;
        tr -= m * (j == 0 ? geom.c.x : j == 1 ? geom.c.y : geom.c.z);
      }
      mv[12 + i] = tr;
    }
    mv[15] = 1.0;
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(mv);

    const cv::Vec3b& bg = config.palette.surround;
    glClearColor(static_cast<float>(bg[2]) / 255.0f, static_cast<float>(bg[1]) / 255.0f,
                 static_cast<float>(bg[0]) / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    glShadeModel(GL_FLAT);
    DrawScene(config);
    glFinish();
    if (glGetError() != GL_NO_ERROR) throw std::runtime_error("camera: GL error in static scene");
  }
  cv::Mat bgr;
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  rgba.release();
  cv::flip(bgr, bgr, 0);  // GL rows are bottom-up
  if (ss == 1) return bgr;
  cv::Mat out;
  cv::resize(bgr, out, size, 0, 0, cv::INTER_AREA);
  return out;
}

}  // namespace sb::camera::internal
