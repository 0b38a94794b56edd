#pragma once
// `soccerbench serve`: a match whose teams may be external programs speaking
// FIRASim's protocol (Environment out, Packet in) and VSSReferee's (commands
// out, placements in). Built-in teams play through the same MatchRunner as
// `match`, so an external team meets exactly the bench's opponents.

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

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
  /// Wall time to wait for each external team's first command. Lockstep: frame 0
  /// is resent meanwhile, and a team silent by then ends the match (ServeEnd::kNoTeam;
  /// one that commands some of its robots plays on with late frames). Paced: a
  /// notice, and play goes on.
  int wait_ms = 30000;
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

/// How a match of serve ended.
enum class ServeEnd {
  kFull,         ///< played to the end
  kInterrupted,  ///< ServeHooks::stop was raised: the record covers played_s only
  kNoTeam,       ///< lockstep: an external team sent nothing within wait_ms
};

/// The match record and the counters.
struct ServeResult {
  match::MatchResult match;
  ServeStats stats;
  ServeEnd end = ServeEnd::kFull;
  double played_s = 0.0;  ///< simulated time played (the duration unless interrupted)
  TeamColor silent = TeamColor::kYellow;  ///< kNoTeam: the first team that sent nothing
};

/// Where serve stands, for a progress line.
struct ServeProgress {
  double time_s = 0.0;       ///< simulated time played
  Score score;               ///< goals so far
  std::int64_t frames = 0;   ///< Environment packets sent
  std::int64_t packets = 0;  ///< command packets received from external teams
};

/// What serve tells while it runs; every member is optional.
struct ServeHooks {
  /// One-line notices for stderr: the sides it waits for (once the sockets are
  /// bound, so a team started then is heard), a team still silent after wait_ms.
  std::function<void(const std::string&)> notice;
  /// Once per simulated second of play.
  std::function<void(const ServeProgress&)> progress;
  /// Polled every period and every 50 ms of waiting: once true, the match ends
  /// where it is (ServeEnd::kInterrupted). A signal handler's flag.
  const std::atomic<bool>* stop = nullptr;
};

/// The notice for one external team: "waiting for yellow commands on
/// 127.0.0.1:20011 (port offset 0); vision on 224.0.0.1:10002".
std::string WaitingLine(TeamColor team, const Endpoints& e);

/// Plays one match. `observer` (optional) sees every frame.
/// Throws std::runtime_error when a socket cannot be opened (port in use).
ServeResult Serve(const match::MatchConfig& config, std::uint64_t seed, const ServeOptions& options,
                  match::MatchObserver* observer = nullptr, const ServeHooks& hooks = {});

}  // namespace sb::net
