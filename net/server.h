#pragma once
// `soccerbench serve`: a match whose teams may be external programs speaking
// FIRASim's protocol (Environment out, Packet in) and VSSReferee's (commands
// out, placements in). Built-in teams play through the same MatchRunner as
// `match`, so an external team meets exactly the bench's opponents.

#include <array>
#include <cstdint>
#include <functional>

#include "match/match.h"
#include "match/observer.h"
#include "net/codec.h"
#include "net/udp.h"

namespace sb::net {

/// How serve runs.
struct ServeOptions {
  std::array<bool, 2> external{};  ///< by TeamColor: driven over the network
  /// Pace: simulated seconds per wall second (1 = FIRASim's real time); 0 = as fast
  /// as possible.
  double speed = 1.0;
  /// Lockstep: each period waits until every external team has commanded each of
  /// its active robots since the last frame, or until sync_timeout_ms (wall).
  bool sync = false;
  int sync_timeout_ms = 200;
  /// Lockstep only: wall time to wait for the first answer of each external team
  /// (frame 0 is resent meanwhile); teams not up by then play on with late frames.
  int start_timeout_ms = 10000;
  /// Simulated ms of each stoppage (kickoff, free ball): play is frozen, placements
  /// are taken, then GAME_ON. 0: play resumes at once.
  int stoppage_ms = 500;
  /// The match opens with a kickoff stoppage (off for scenarios, which start in play).
  bool kickoff_stoppage = true;
  Endpoints endpoints;
};

/// What serve counted, besides the match record.
struct ServeStats {
  std::array<TeamCounters, 2> teams;   ///< by TeamColor
  std::int64_t malformed = 0;          ///< datagrams that were not a Packet / Placement
  std::int64_t ball_replacements = 0;  ///< ball placed by a Replacement
  std::int64_t frames_sent = 0;        ///< Environment packets
  std::int64_t send_failures = 0;      ///< datagrams the kernel refused
  std::int64_t referee_commands = 0;   ///< VSSRef_Command packets
  std::int64_t stoppages = 0;          ///< kickoff / free-ball stoppages held
  double send_latency_ms_p50 = 0.0;    ///< end of a physics period -> Environment sent
  double send_latency_ms_p99 = 0.0;
};

/// The match record and the counters.
struct ServeResult {
  match::MatchResult match;
  ServeStats stats;
};

/// Plays one match. `observer` (optional) sees every frame; `progress`
/// (optional) is called with the simulated time about once per simulated second.
/// Throws std::runtime_error when a socket cannot be opened (port in use).
ServeResult Serve(const match::MatchConfig& config, std::uint64_t seed, const ServeOptions& options,
                  match::MatchObserver* observer = nullptr,
                  const std::function<void(double)>& progress = {});

}  // namespace sb::net
