#pragma once
// FIRASim / VSSReferee messages <-> soccerbench values. Pure functions over
// bytes: no sockets here, so the decoders can be fuzzed and unit-tested.
//
// Units on the wire: metres, origin at the centre, x along the length, radians
// in (-pi, pi] -- except replacements and placements, whose orientation is in
// degrees, as FIRASim reads it. Wheel speeds are rad/s of FIRASim's 0.02 m wheel.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/field.h"
#include "common/types.h"
#include "common/world_state.h"

namespace sb::net {

/// FIRASim's wheel radius: a command of w rad/s asks for w * 0.02 m/s at the ground.
constexpr double kFiraWheelRadiusM = 0.02;
/// Datagrams longer than this are refused unread (a full Packet is ~200 bytes).
constexpr std::size_t kMaxDatagramBytes = 8192;

/// A team's wheel speed in m/s from FIRASim's rad/s.
constexpr double WheelFromFira(double rad_s) { return rad_s * kFiraWheelRadiusM; }
/// FIRASim's rad/s for a ground speed in m/s.
constexpr double WheelToFira(double mps) { return mps / kFiraWheelRadiusM; }

/// One vision frame as a team sees it (truth or filtered estimates).
struct FeedFrame {
  std::uint32_t step_ms = 0;                                   ///< simulated time, ms
  std::optional<BallState> ball;                               ///< absent: not seen
  std::array<std::optional<RobotState>, kNumRobots> robots{};  ///< by RobotIndex; absent: not seen
  Score score;                                                 ///< goals so far
};

/// Encodes an Environment packet (Frame, Field, goals).
std::string EncodeEnvironment(const FeedFrame& frame, const FieldGeometry& field);
/// Decodes an Environment packet; nullopt when malformed or not finite.
std::optional<FeedFrame> DecodeEnvironment(const void* data, std::size_t size);

/// What a team's datagrams amounted to (the "external" counters of a record).
struct TeamCounters {
  std::int64_t packets = 0;       ///< datagrams that carried something for this team
  std::int64_t commands = 0;      ///< wheel commands accepted
  std::int64_t dropped = 0;       ///< commands or placements refused: NaN / inf / off the pitch
  std::int64_t ignored = 0;       ///< commands for robot ids >= 3
  std::int64_t saturated = 0;     ///< commands beyond the wheel limit (clamped)
  std::int64_t late = 0;          ///< lockstep frames that timed out waiting for this team
  std::int64_t replacements = 0;  ///< robots replaced (FIRASim Replacement)
  std::int64_t placements = 0;    ///< robots placed by the team in a stoppage (VSSRef)
};

/// A robot to be put somewhere (replacement or placement).
struct RobotPlacement {
  RobotId id;
  Pose2 pose;          ///< radians here (converted from the wire's degrees)
  bool active = true;  ///< FIRASim's turnon
};

/// A decoded FIRASim Packet.
struct DecodedPacket {
  /// Wheel speeds in m/s, saturated to the limit, by RobotIndex; absent: not commanded.
  std::array<std::optional<WheelCommand>, kNumRobots> wheels{};
  std::optional<BallState> ball;         ///< ball replacement
  std::vector<RobotPlacement> robots;    ///< robot replacements (finite, on the pitch)
  std::array<TeamCounters, 2> counters;  ///< this packet's counts, by TeamColor
};

/// Decodes a Packet; nullopt when it is not one (malformed, truncated, oversized).
/// Non-finite values are dropped, ids >= 3 ignored, wheels beyond max_wheel_mps
/// clamped, replaced bodies off the pitch dropped; each is counted.
std::optional<DecodedPacket> DecodePacket(const void* data, std::size_t size, double max_wheel_mps,
                                          const FieldGeometry& field);

/// Encodes a Packet of wheel commands (m/s, converted to FIRASim's rad/s) for
/// a team's robots 0..2.
std::string EncodeCommands(TeamColor team, const std::array<WheelCommand, kRobotsPerTeam>& wheels);

/// Encodes a Packet with a replacement (ball and/or robots; orientation sent in degrees).
std::string EncodeReplacement(const std::optional<BallState>& ball,
                              const std::vector<RobotPlacement>& robots);

/// VSSReferee's fouls (wire values).
enum class Foul {
  kFreeKick = 0,
  kPenaltyKick = 1,
  kGoalKick = 2,
  kFreeBall = 3,
  kKickoff = 4,
  kStop = 5,
  kGameOn = 6,
  kHalt = 7,
};

/// One referee command.
struct RefereeCommand {
  Foul foul = Foul::kStop;
  std::optional<TeamColor> team;  ///< the team the foul is for; absent: NONE
  int quadrant = 0;               ///< 0 none, 1 top right, then anticlockwise
  double timestamp_s = 0.0;       ///< simulated time
  int half = 0;                   ///< 0 none, 1 first, 2 second
};

/// The quadrant (1..4) a point lies in: 1 top right (x > 0, y > 0), then anticlockwise.
int QuadrantOf(Vec2 p);

/// Encodes a VSSRef_Command.
std::string EncodeRefereeCommand(const RefereeCommand& cmd);
/// Decodes a VSSRef_Command; nullopt when malformed.
std::optional<RefereeCommand> DecodeRefereeCommand(const void* data, std::size_t size);

/// A team's placement in a stoppage.
struct Placement {
  TeamColor team = TeamColor::kYellow;
  std::vector<RobotPlacement> robots;  ///< finite and on the pitch
  std::int64_t dropped = 0;            ///< robots refused (bad id, NaN, off the pitch)
};

/// Encodes a VSSRef_Placement (orientation in degrees).
std::string EncodePlacement(const Placement& p);
/// Decodes a VSSRef_Placement; nullopt when malformed or the colour is NONE.
std::optional<Placement> DecodePlacement(const void* data, std::size_t size,
                                         const FieldGeometry& field);

}  // namespace sb::net
