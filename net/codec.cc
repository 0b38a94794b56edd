#include "net/codec.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/angle.h"
#include "net/proto/packet.pb.h"
#include "net/proto/vssref_command.pb.h"
#include "net/proto/vssref_placement.pb.h"
#include "sim/sim.h"

namespace sb::net {
namespace {

bool Finite(std::initializer_list<double> v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

template <typename Msg>
bool Parse(Msg* msg, const void* data, std::size_t size) {
  if (size > kMaxDatagramBytes) return false;
  return msg->ParseFromArray(data, static_cast<int>(size));
}

// Clamps a wheel to +-limit; true when it had to.
bool Clamp(double* v, double limit) {
  if (std::fabs(*v) <= limit) return false;
  *v = std::copysign(limit, *v);
  return true;
}

void FillRobot(fira_message::Robot* out, int id, const RobotState& r) {
  out->set_robot_id(static_cast<std::uint32_t>(id));
  out->set_x(r.pose.x);
  out->set_y(r.pose.y);
  out->set_orientation(WrapAngle(r.pose.theta));
  out->set_vx(r.twist.vx);
  out->set_vy(r.twist.vy);
  out->set_vorientation(r.twist.omega);
}

// A robot placed from the wire (orientation in degrees): nullopt when refused.
std::optional<RobotPlacement> Placed(TeamColor team, std::uint32_t id, double x, double y,
                                     double deg, bool active, const FieldGeometry& field) {
  if (id >= static_cast<std::uint32_t>(kRobotsPerTeam)) return std::nullopt;
  if (!Finite({x, y, deg}) || !sim::InsidePitch(field, {x, y})) return std::nullopt;
  return RobotPlacement{{team, static_cast<int>(id)}, {x, y, WrapAngle(DegToRad(deg))}, active};
}

}  // namespace

std::string EncodeEnvironment(const FeedFrame& f, const FieldGeometry& field) {
  fira_message::sim_to_ref::Environment env;
  env.set_step(f.step_ms);
  auto* frame = env.mutable_frame();
  if (f.ball) {
    auto* b = frame->mutable_ball();
    b->set_x(f.ball->pos.x);
    b->set_y(f.ball->pos.y);
    b->set_vx(f.ball->vel.x);
    b->set_vy(f.ball->vel.y);
  }
  for (int i = 0; i < kNumRobots; ++i) {
    if (!f.robots[i]) continue;
    const RobotId id = RobotAt(i);
    FillRobot(id.team == TeamColor::kYellow ? frame->add_robots_yellow() : frame->add_robots_blue(),
              id.id, *f.robots[i]);
  }
  auto* fd = env.mutable_field();
  fd->set_width(field.width_m);
  fd->set_length(field.length_m);
  fd->set_goal_width(field.goal_width_m);
  fd->set_goal_depth(field.goal_depth_m);
  fd->set_center_radius(field.center_circle_radius_m);
  fd->set_penalty_width(field.goal_area_width_m);
  fd->set_penalty_depth(field.goal_area_depth_m);
  fd->set_penalty_point(0.35);  // VSSS penalty mark, from the goal line
  env.set_goals_yellow(static_cast<std::uint32_t>(f.score.yellow));
  env.set_goals_blue(static_cast<std::uint32_t>(f.score.blue));
  return env.SerializeAsString();
}

std::optional<FeedFrame> DecodeEnvironment(const void* data, std::size_t size) {
  fira_message::sim_to_ref::Environment env;
  if (!Parse(&env, data, size)) return std::nullopt;
  FeedFrame f;
  f.step_ms = env.step();
  f.score = {static_cast<int>(env.goals_yellow()), static_cast<int>(env.goals_blue())};
  const auto& frame = env.frame();
  if (frame.has_ball()) {
    const auto& b = frame.ball();
    if (!Finite({b.x(), b.y(), b.vx(), b.vy()})) return std::nullopt;
    f.ball = BallState{{b.x(), b.y()}, {b.vx(), b.vy()}};
  }
  for (int team = 0; team < 2; ++team) {
    const auto& list = team == 0 ? frame.robots_yellow() : frame.robots_blue();
    for (const auto& r : list) {
      if (r.robot_id() >= static_cast<std::uint32_t>(kRobotsPerTeam)) continue;
      if (!Finite({r.x(), r.y(), r.orientation(), r.vx(), r.vy(), r.vorientation()})) {
        return std::nullopt;
      }
      RobotState s;
      s.pose = {r.x(), r.y(), r.orientation()};
      s.twist = {r.vx(), r.vy(), r.vorientation()};
      f.robots[RobotIndex({static_cast<TeamColor>(team), static_cast<int>(r.robot_id())})] = s;
    }
  }
  return f;
}

std::optional<DecodedPacket> DecodePacket(const void* data, std::size_t size, double max_wheel_mps,
                                          const FieldGeometry& field) {
  fira_message::sim_to_ref::Packet pkt;
  if (!Parse(&pkt, data, size)) return std::nullopt;
  DecodedPacket out;
  std::array<bool, 2> touched{};
  for (const auto& c : pkt.cmd().robot_commands()) {
    const int team = c.yellowteam() ? 0 : 1;
    TeamCounters& n = out.counters[team];
    touched[team] = true;
    if (c.id() >= static_cast<std::uint32_t>(kRobotsPerTeam)) {
      ++n.ignored;
      continue;
    }
    if (!Finite({c.wheel_left(), c.wheel_right()})) {
      ++n.dropped;
      continue;
    }
    WheelCommand w{WheelFromFira(c.wheel_left()), WheelFromFira(c.wheel_right())};
    const bool clamped_l = Clamp(&w.left_mps, max_wheel_mps);
    const bool clamped_r = Clamp(&w.right_mps, max_wheel_mps);
    if (clamped_l || clamped_r) ++n.saturated;
    ++n.commands;
    out.wheels[RobotIndex({static_cast<TeamColor>(team), static_cast<int>(c.id())})] = w;
  }
  if (pkt.has_replace()) {
    const auto& rep = pkt.replace();
    if (rep.has_ball()) {
      const auto& b = rep.ball();
      if (Finite({b.x(), b.y(), b.vx(), b.vy()}) && sim::InsidePitch(field, {b.x(), b.y()})) {
        out.ball = BallState{{b.x(), b.y()}, {b.vx(), b.vy()}};
      } else {
        ++out.counters[0].dropped;  // not attributable to a team: counted on yellow's
      }
    }
    for (const auto& r : rep.robots()) {
      const int team = r.yellowteam() ? 0 : 1;
      touched[team] = true;
      const auto& p = r.position();
      const auto placed = Placed(static_cast<TeamColor>(team), p.robot_id(), p.x(), p.y(),
                                 p.orientation(), r.turnon(), field);
      if (placed) {
        out.robots.push_back(*placed);
        ++out.counters[team].replacements;
      } else {
        ++out.counters[team].dropped;
      }
    }
  }
  for (int team = 0; team < 2; ++team) {
    if (touched[team]) ++out.counters[team].packets;
  }
  return out;
}

std::string EncodeCommands(TeamColor team, const std::array<WheelCommand, kRobotsPerTeam>& wheels) {
  fira_message::sim_to_ref::Packet pkt;
  auto* cmds = pkt.mutable_cmd();
  for (int id = 0; id < kRobotsPerTeam; ++id) {
    auto* c = cmds->add_robot_commands();
    c->set_id(static_cast<std::uint32_t>(id));
    c->set_yellowteam(team == TeamColor::kYellow);
    c->set_wheel_left(WheelToFira(wheels[id].left_mps));
    c->set_wheel_right(WheelToFira(wheels[id].right_mps));
  }
  return pkt.SerializeAsString();
}

std::string EncodeReplacement(const std::optional<BallState>& ball,
                              const std::vector<RobotPlacement>& robots) {
  fira_message::sim_to_ref::Packet pkt;
  auto* rep = pkt.mutable_replace();
  if (ball) {
    auto* b = rep->mutable_ball();
    b->set_x(ball->pos.x);
    b->set_y(ball->pos.y);
    b->set_vx(ball->vel.x);
    b->set_vy(ball->vel.y);
  }
  for (const RobotPlacement& r : robots) {
    auto* out = rep->add_robots();
    out->set_yellowteam(r.id.team == TeamColor::kYellow);
    out->set_turnon(r.active);
    auto* p = out->mutable_position();
    p->set_robot_id(static_cast<std::uint32_t>(r.id.id));
    p->set_x(r.pose.x);
    p->set_y(r.pose.y);
    p->set_orientation(RadToDeg(r.pose.theta));
  }
  return pkt.SerializeAsString();
}

int QuadrantOf(Vec2 p) {
  if (p.y >= 0) return p.x >= 0 ? 1 : 2;
  return p.x < 0 ? 3 : 4;
}

std::string EncodeRefereeCommand(const RefereeCommand& cmd) {
  VSSRef::ref_to_team::VSSRef_Command m;
  m.set_foul(static_cast<VSSRef::Foul>(cmd.foul));
  m.set_teamcolor(!cmd.team                         ? VSSRef::NONE
                  : *cmd.team == TeamColor::kYellow ? VSSRef::YELLOW
                                                    : VSSRef::BLUE);
  m.set_foulquadrant(static_cast<VSSRef::Quadrant>(cmd.quadrant));
  m.set_timestamp(cmd.timestamp_s);
  m.set_gamehalf(static_cast<VSSRef::Half>(cmd.half));
  return m.SerializeAsString();
}

std::optional<RefereeCommand> DecodeRefereeCommand(const void* data, std::size_t size) {
  VSSRef::ref_to_team::VSSRef_Command m;
  if (!Parse(&m, data, size)) return std::nullopt;
  if (!VSSRef::Foul_IsValid(m.foul()) || !std::isfinite(m.timestamp())) return std::nullopt;
  RefereeCommand c;
  c.foul = static_cast<Foul>(m.foul());
  if (m.teamcolor() == VSSRef::YELLOW) c.team = TeamColor::kYellow;
  if (m.teamcolor() == VSSRef::BLUE) c.team = TeamColor::kBlue;
  c.quadrant = std::clamp(static_cast<int>(m.foulquadrant()), 0, 4);
  c.timestamp_s = m.timestamp();
  c.half = std::clamp(static_cast<int>(m.gamehalf()), 0, 5);
  return c;
}

std::string EncodePlacement(const Placement& p) {
  VSSRef::team_to_ref::VSSRef_Placement m;
  auto* w = m.mutable_world();
  w->set_teamcolor(p.team == TeamColor::kYellow ? VSSRef::YELLOW : VSSRef::BLUE);
  for (const RobotPlacement& r : p.robots) {
    auto* out = w->add_robots();
    out->set_robot_id(static_cast<std::uint32_t>(r.id.id));
    out->set_x(r.pose.x);
    out->set_y(r.pose.y);
    out->set_orientation(RadToDeg(r.pose.theta));
  }
  return m.SerializeAsString();
}

std::optional<Placement> DecodePlacement(const void* data, std::size_t size,
                                         const FieldGeometry& field) {
  VSSRef::team_to_ref::VSSRef_Placement m;
  if (!Parse(&m, data, size)) return std::nullopt;
  const auto color = m.world().teamcolor();
  if (color != VSSRef::YELLOW && color != VSSRef::BLUE) return std::nullopt;
  Placement p;
  p.team = color == VSSRef::YELLOW ? TeamColor::kYellow : TeamColor::kBlue;
  for (const auto& r : m.world().robots()) {
    const auto placed = Placed(p.team, r.robot_id(), r.x(), r.y(), r.orientation(), true, field);
    if (placed) {
      p.robots.push_back(*placed);
    } else {
      ++p.dropped;
    }
  }
  return p;
}

}  // namespace sb::net
