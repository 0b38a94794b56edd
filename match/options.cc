#include "match/options.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sb::match {
namespace {

bool Finite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

}  // namespace

void CameraOverrides::MergeFrom(const CameraOverrides& over) {
  const auto take = [](const auto& from, auto* to) {
    if (from) *to = from;
  };
  take(over.noise_sigma, &noise_sigma);
  take(over.vignetting, &vignetting);
  take(over.flicker, &flicker);
  take(over.exposure_s, &exposure_s);
  take(over.drop_rate, &drop_rate);
  take(over.tilt_deg, &tilt_deg);
  take(over.k1, &k1);
  take(over.width_px, &width_px);
  take(over.height_px, &height_px);
  take(over.position, &position);
  take(over.roll_deg, &roll_deg);
  take(over.yaw_deg, &yaw_deg);
  take(over.fov_y_deg, &fov_y_deg);
  take(over.k2, &k2);
  take(over.lighting_gradient, &lighting_gradient);
  take(over.light_gain, &light_gain);
  take(over.max_blur_samples, &max_blur_samples);
  for (const camera::ClassColor& c : over.palette) {
    bool known = false;
    for (camera::ClassColor& mine : palette) {
      if (mine.name == c.name) {
        mine.bgr = c.bgr;
        known = true;
      }
    }
    if (!known) palette.push_back(c);
  }
}

void ApplyCameraOverrides(const CameraOverrides& o, camera::CameraConfig* c) {
  const auto set = [](const auto& from, auto* to) {
    if (from) *to = *from;
  };
  camera::Imperfections& im = c->imperfections;
  set(o.noise_sigma, &im.noise_sigma);
  set(o.vignetting, &im.vignetting);
  set(o.flicker, &im.flicker);
  set(o.exposure_s, &im.exposure_s);
  set(o.drop_rate, &im.drop_rate);
  set(o.lighting_gradient, &im.lighting_gradient);
  set(o.light_gain, &im.light_gain);
  set(o.max_blur_samples, &im.max_blur_samples);
  camera::CameraModel& m = c->model;
  set(o.tilt_deg, &m.tilt_deg);
  set(o.k1, &m.k1);
  set(o.width_px, &m.width_px);
  set(o.height_px, &m.height_px);
  set(o.position, &m.position);
  set(o.roll_deg, &m.roll_deg);
  set(o.yaw_deg, &m.yaw_deg);
  set(o.fov_y_deg, &m.fov_y_deg);
  set(o.k2, &m.k2);
  camera::Palette& p = c->palette;
  for (const camera::ClassColor& cc : o.palette) {
    cv::Vec3b* scene = cc.name == "field"        ? &p.field
                       : cc.name == "line"       ? &p.line
                       : cc.name == "wall"       ? &p.wall
                       : cc.name == "wall_top"   ? &p.wall_top
                       : cc.name == "surround"   ? &p.surround
                       : cc.name == "robot_top"  ? &p.robot_top
                       : cc.name == "robot_side" ? &p.robot_side
                                                 : nullptr;
    if (scene != nullptr) {
      *scene = cc.bgr;
      continue;
    }
    bool known = false;
    for (camera::ClassColor& k : p.classes) {
      if (k.name == cc.name) {
        k.bgr = cc.bgr;
        known = true;
      }
    }
    if (!known) p.classes.push_back(cc);
  }
}

void Validate(const MatchOptions& o) {
  if (!(o.duration_s > 0.0) || !std::isfinite(o.duration_s) || o.duration_s > 86400.0) {
    throw std::invalid_argument("duration_s must be in (0, 86400]");
  }
  if (o.period_ms < 1 || o.period_ms > 1000)
    throw std::invalid_argument("period_ms must be 1..1000");
  if (o.latency_ms < 0 || o.latency_ms > 2000)
    throw std::invalid_argument("latency_ms must be 0..2000");
  const auto& n = o.truth_noise;
  if (!(n.pos_sigma_m >= 0.0) || !(n.heading_sigma_rad >= 0.0) || !(n.drop_rate >= 0.0) ||
      !(n.drop_rate < 1.0)) {
    throw std::invalid_argument("truth_noise: sigmas must be >= 0 and drop_rate in [0, 1)");
  }
  if (o.stuck_s && !(*o.stuck_s > 0.0)) throw std::invalid_argument("referee.stuck_s must be > 0");
  if (o.forecast_steps < 0 || o.forecast_steps > 1000) {
    throw std::invalid_argument("forecast_steps must be 0..1000");
  }
  const Faults& f = o.faults;
  if (!(f.drop_burst_per_s >= 0.0) || !(f.drop_burst_per_s <= 100.0)) {
    throw std::invalid_argument("faults.drop_burst_per_s must be in [0, 100]");
  }
  if (f.drop_burst_frames < 0 || f.drop_burst_frames > 100000) {
    throw std::invalid_argument("faults.drop_burst_frames must be 0..100000");
  }
  if (f.drop_burst_per_s > 0.0 && f.drop_burst_frames < 1) {
    throw std::invalid_argument("faults.drop_burst_per_s needs drop_burst_frames >= 1");
  }
  for (const auto& b : f.battery_out_s) {
    if (b && !(*b >= 0.0 && *b <= 86400.0)) {
      throw std::invalid_argument("faults.battery_out_s must be in [0, 86400]");
    }
  }
  for (const auto& r : f.remove_s) {
    if (r && !(*r >= 0.0 && *r <= 86400.0)) {
      throw std::invalid_argument("faults.remove_s must be in [0, 86400]");
    }
  }
  if (f.occlusions.size() > 1000) throw std::invalid_argument("faults.occlusions: at most 1000");
  for (const Occlusion& oc : f.occlusions) {
    if (!(oc.at_s >= 0.0 && oc.at_s <= 86400.0) || oc.frames < 1 || oc.frames > 100000) {
      throw std::invalid_argument("faults.occlusions: at_s in [0, 86400], frames 1..100000");
    }
    if (oc.rect_m) {
      const auto& r = *oc.rect_m;
      for (double v : r) {
        if (!std::isfinite(v)) throw std::invalid_argument("faults.occlusions.rect_m: not finite");
      }
      if (!(r[2] > r[0] && r[3] > r[1])) {
        throw std::invalid_argument("faults.occlusions.rect_m: needs x0 < x1 and y0 < y1");
      }
    }
  }
  auto burst = [](double per_s, int frames, const char* name) {
    if (!(per_s >= 0.0 && per_s <= 100.0) || frames < 0 || frames > 100000) {
      throw std::invalid_argument(std::string("faults.") + name +
                                  "_per_s must be in [0, 100], its frames 0..100000");
    }
    if (per_s > 0.0 && frames < 1) {
      throw std::invalid_argument(std::string("faults.") + name + "_per_s needs " + name +
                                  "_frames >= 1");
    }
  };
  burst(f.slip_burst_per_s, f.slip_burst_frames, "slip_burst");
  burst(f.latency_spike_per_s, f.latency_spike_frames, "latency_spike");
  if (!(f.slip_fraction >= 0.0 && f.slip_fraction <= 1.0)) {
    throw std::invalid_argument("faults.slip_fraction must be in [0, 1]");
  }
  if (f.latency_spike_ms < 0 || f.latency_spike_ms > 2000) {
    throw std::invalid_argument("faults.latency_spike_ms must be 0..2000");
  }
  if (f.light_step && (!(f.light_step->at_s >= 0.0 && f.light_step->at_s <= 86400.0) ||
                       !(f.light_step->gain > 0.0 && f.light_step->gain <= 4.0))) {
    throw std::invalid_argument("faults.light_step: at_s in [0, 86400], gain in (0, 4]");
  }
  if (const auto& b = f.camera_bump) {
    if (!(b->at_s >= 0.0 && b->at_s <= 86400.0) || !(std::fabs(b->du_px) <= 200.0) ||
        !(std::fabs(b->dv_px) <= 200.0) || !(std::fabs(b->rot_deg) <= 45.0)) {
      throw std::invalid_argument(
          "faults.camera_bump: at_s in [0, 86400], shifts within 200 px, rot_deg within 45");
    }
  }
  if (const auto& d = f.color_drift) {
    if (!(std::fabs(d->hue_deg_per_min) <= 360.0) || !(std::fabs(d->gain_per_min) <= 10.0)) {
      throw std::invalid_argument(
          "faults.color_drift: hue_deg_per_min within 360, gain_per_min within 10");
    }
  }
  for (const auto& s : o.settings) {
    s.gains.Validate();
    s.arrival.Validate();
  }
  for (const auto& r : o.initial.robots) {
    if (r.id.id < 0 || r.id.id >= kRobotsPerTeam)
      throw std::invalid_argument("robot id out of range");
    if (!Finite(r.pose) || !std::isfinite(r.twist.vx) || !std::isfinite(r.twist.vy) ||
        !std::isfinite(r.twist.omega)) {
      throw std::invalid_argument("robot placement is not finite");
    }
    if (r.goto_target && !Finite(*r.goto_target)) throw std::invalid_argument("goto is not finite");
  }
}

}  // namespace sb::match
