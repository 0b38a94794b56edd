// The static pitch rasterised once with OSMesa (llvmpipe, legacy GL 1.x
// calls): floor, painted lines, and the walls, goals and corner triangles as
// 3-D boxes so a tilted camera sees their sides. The calls are recorded here and
// replayed by the soccerbench-scene child process (sim/camera/gl_list.h says why).

#include <cmath>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "common/angle.h"
#include "sim/camera/camera_geometry.h"
#include "sim/camera/gl_client.h"
#include "sim/camera/gl_list.h"

namespace sb::camera::internal {
namespace {

using gl::DepthFunc;
using gl::Primitive;

void Color(gl::Job& j, const cv::Vec3b& bgr, double shade = 1.0) {
  auto c = [&](int i) {
    return static_cast<std::uint8_t>(std::lround(std::min(255.0, bgr[i] * shade)));
  };
  j.Color(c(2), c(1), c(0));
}

/// Floor quad of a painted segment a-b, width w, ends extended by w/2.
void Segment(gl::Job& j, double ax, double ay, double bx, double by, double w) {
  const double len = std::hypot(bx - ax, by - ay);
  const double ux = (bx - ax) / len, uy = (by - ay) / len;
  const double nx = -uy * 0.5 * w, ny = ux * 0.5 * w;
  ax -= ux * 0.5 * w;
  ay -= uy * 0.5 * w;
  bx += ux * 0.5 * w;
  by += uy * 0.5 * w;
  j.Begin(Primitive::kQuads);
  j.Vertex(ax + nx, ay + ny, 0);
  j.Vertex(ax - nx, ay - ny, 0);
  j.Vertex(bx - nx, by - ny, 0);
  j.Vertex(bx + nx, by + ny, 0);
  j.End();
}

/// Axis-aligned box [x0,x1] x [y0,y1] x [0,h]: sides shaded by their direction.
void Box(gl::Job& j, double x0, double x1, double y0, double y1, double h, const Palette& p) {
  Color(j, p.wall_top);
  j.Begin(Primitive::kQuads);
  j.Vertex(x0, y0, h);
  j.Vertex(x1, y0, h);
  j.Vertex(x1, y1, h);
  j.Vertex(x0, y1, h);
  j.End();
  Color(j, p.wall, 0.8);  // faces towards -x / +x
  j.Begin(Primitive::kQuads);
  j.Vertex(x0, y0, 0);
  j.Vertex(x0, y1, 0);
  j.Vertex(x0, y1, h);
  j.Vertex(x0, y0, h);
  j.Vertex(x1, y0, 0);
  j.Vertex(x1, y1, 0);
  j.Vertex(x1, y1, h);
  j.Vertex(x1, y0, h);
  j.End();
  Color(j, p.wall, 1.0);  // faces towards -y / +y
  j.Begin(Primitive::kQuads);
  j.Vertex(x0, y0, 0);
  j.Vertex(x1, y0, 0);
  j.Vertex(x1, y0, h);
  j.Vertex(x0, y0, h);
  j.Vertex(x0, y1, 0);
  j.Vertex(x1, y1, 0);
  j.Vertex(x1, y1, h);
  j.Vertex(x0, y1, h);
  j.End();
}

/// Corner triangle prism with right-angle vertex (cx, cy) and legs along -sx, -sy.
void CornerTriangle(gl::Job& j, double cx, double cy, double sx, double sy, double c, double h,
                    const Palette& p) {
  const double ax = cx - sx * c, ay = cy;  // on the side wall
  const double bx = cx, by = cy - sy * c;  // on the goal-line wall
  Color(j, p.wall_top);
  j.Begin(Primitive::kTriangles);
  j.Vertex(cx, cy, h);
  j.Vertex(ax, ay, h);
  j.Vertex(bx, by, h);
  j.End();
  Color(j, p.wall, 0.9);  // the hypotenuse face, towards the pitch
  j.Begin(Primitive::kQuads);
  j.Vertex(ax, ay, 0);
  j.Vertex(bx, by, 0);
  j.Vertex(bx, by, h);
  j.Vertex(ax, ay, h);
  j.End();
}

void DrawScene(gl::Job& j, const CameraConfig& cfg) {
  const FieldGeometry& f = cfg.field;
  const Palette& p = cfg.palette;
  const double hl = f.HalfLength(), hw = f.HalfWidth(), hg = f.HalfGoal();
  const double c = f.corner_m, t = f.wall_thickness_m, h = f.wall_height_m;
  const double d = f.goal_depth_m, w = f.line_width_m;

  // Floor layers in painter's order; depth is written so the walls occlude them.
  j.Depth(DepthFunc::kAlways);
  Color(j, p.field);
  j.Begin(Primitive::kPolygon);  // the playable area minus the corner triangles (convex octagon)
  j.Vertex(-hl + c, -hw, 0);
  j.Vertex(hl - c, -hw, 0);
  j.Vertex(hl, -hw + c, 0);
  j.Vertex(hl, hw - c, 0);
  j.Vertex(hl - c, hw, 0);
  j.Vertex(-hl + c, hw, 0);
  j.Vertex(-hl, hw - c, 0);
  j.Vertex(-hl, -hw + c, 0);
  j.End();
  j.Begin(Primitive::kQuads);  // goal floors
  for (double sx : {-1.0, 1.0}) {
    j.Vertex(sx * hl, -hg, 0);
    j.Vertex(sx * (hl + d), -hg, 0);
    j.Vertex(sx * (hl + d), hg, 0);
    j.Vertex(sx * hl, hg, 0);
  }
  j.End();

  Color(j, p.line);
  // Borders just inside the walls, centre line, goal lines and goal areas
  // (centred on their nominal coordinates so landmarks are line centres).
  for (double sy : {-1.0, 1.0})
    Segment(j, -hl + c, sy * (hw - 0.5 * w), hl - c, sy * (hw - 0.5 * w), w);
  Segment(j, 0, -hw + 0.5 * w, 0, hw - 0.5 * w, w);
  const double ad = f.goal_area_depth_m, aw = 0.5 * f.goal_area_width_m;
  for (double sx : {-1.0, 1.0}) {
    Segment(j, sx * (hl - 0.5 * w), -hw + c, sx * (hl - 0.5 * w), hw - c, w);
    Segment(j, sx * (hl - ad), -aw, sx * (hl - ad), aw, w);
    Segment(j, sx * hl, -aw, sx * (hl - ad), -aw, w);
    Segment(j, sx * hl, aw, sx * (hl - ad), aw, w);
  }
  const int kSeg = 128;
  const double r = f.center_circle_radius_m;
  j.Begin(Primitive::kQuadStrip);
  for (int k = 0; k <= kSeg; ++k) {
    const double a = 2.0 * kPi * k / kSeg;
    j.Vertex((r - 0.5 * w) * std::cos(a), (r - 0.5 * w) * std::sin(a), 0);
    j.Vertex((r + 0.5 * w) * std::cos(a), (r + 0.5 * w) * std::sin(a), 0);
  }
  j.End();

  // 3-D walls: side walls, goal-line walls beside the mouths, goal boxes, corners.
  j.Depth(DepthFunc::kLess);
  for (double sy : {-1.0, 1.0}) {
    Box(j, -hl - t, hl + t, sy > 0 ? hw : -hw - t, sy > 0 ? hw + t : -hw, h, p);
  }
  for (double sx : {-1.0, 1.0}) {
    const double x0 = sx > 0 ? hl : -hl - t, x1 = sx > 0 ? hl + t : -hl;
    Box(j, x0, x1, hg, hw, h, p);
    Box(j, x0, x1, -hw, -hg, h, p);
    const double gx0 = sx > 0 ? hl : -hl - d - t, gx1 = sx > 0 ? hl + d + t : -hl;
    Box(j, gx0, gx1, hg, hg + t, h, p);  // goal side walls
    Box(j, gx0, gx1, -hg - t, -hg, h, p);
    const double bx0 = sx > 0 ? hl + d : -hl - d - t, bx1 = sx > 0 ? hl + d + t : -hl - d;
    Box(j, bx0, bx1, -hg - t, hg + t, h, p);  // goal back wall
    for (double sy : {-1.0, 1.0}) CornerTriangle(j, sx * hl, sy * hw, sx, sy, c, h, p);
  }
}

}  // namespace

cv::Mat RenderStaticScene(const CameraConfig& config, const CameraGeometry& geom, cv::Size size,
                          double f, double cx, double cy, int ss) {
  gl::Job job;
  job.width = size.width * ss;
  job.height = size.height * ss;
  const int wb = job.width, hb = job.height;
  // Projection: pixel u = fb x/z + cxb (OpenCV convention) lands on GL window
  // x = u + 0.5; v is flipped because GL rows go bottom-up.
  const double fb = f * ss, cxb = (cx + 0.5) * ss - 0.5, cyb = (cy + 0.5) * ss - 0.5;
  const double n = 0.05, fa = 50.0;
  auto& proj = job.projection;  // column-major, zero elsewhere
  proj[0] = 2.0 * fb / wb;
  proj[8] = -(2.0 * (cxb + 0.5) / wb - 1.0);
  proj[5] = 2.0 * fb / hb;
  proj[9] = -(1.0 - 2.0 * (cyb + 0.5) / hb);
  proj[10] = -(fa + n) / (fa - n);
  proj[14] = -2.0 * fa * n / (fa - n);
  proj[11] = -1.0;
  // Modelview: eye = S R^T (X - c), S = diag(1, -1, -1) (camera y down, z forward -> GL).
  auto& mv = job.modelview;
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
  const cv::Vec3b& bg = config.palette.surround;
  job.clear_rgba = {static_cast<float>(bg[2]) / 255.0f, static_cast<float>(bg[1]) / 255.0f,
                    static_cast<float>(bg[0]) / 255.0f, 1.0f};
  DrawScene(job, config);

  cv::Mat rgba = RasteriseInChild(job);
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
