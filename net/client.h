#pragma once
// `soccerbench client`: one of our teams (fuzzy or proportional) playing inside
// FIRASim, or any server that speaks its protocol (soccerbench serve). It reads
// Environment and VSSRef_Command and answers every frame with one Packet of
// wheel commands, through the same filters, predictor and strategy as a match.

#include <cstdint>
#include <functional>

#include "common/types.h"
#include "match/match.h"
#include "net/udp.h"

namespace sb::net {

/// How the client plays.
struct ClientOptions {
  TeamColor team = TeamColor::kYellow;  ///< our colour
  bool defends_left = true;             ///< our goal is at x < 0 (first half)
  bool switch_sides_at_half = false;    ///< the goals swap at SECOND_HALF
  /// How far ahead of a frame the controllers act: the server's actuation
  /// latency (serve's default is the match default, 35 ms).
  int lead_ms = 35;
  double duration_s = 0.0;       ///< stop after this much simulated time (0: at HALT)
  int start_timeout_ms = 30000;  ///< wall time to wait for the first frame
  int idle_timeout_ms = 3000;    ///< wall time without frames that ends the client
  bool keep_going = false;       ///< play on after HALT (several matches); idle ends it
  Endpoints endpoints;
};

/// What the client did.
struct ClientStats {
  std::int64_t frames = 0;         ///< Environment packets acted on
  std::int64_t matches = 0;        ///< matches seen (the server's clock going back starts one)
  std::int64_t repeated = 0;       ///< frames seen again (answered with the same commands)
  std::int64_t malformed = 0;      ///< datagrams that were not an Environment / command
  std::int64_t commands_sent = 0;  ///< Packets sent
  std::int64_t referee_commands = 0;
  std::uint32_t last_step_ms = 0;  ///< simulated time of the last frame
  Score score;                     ///< goals in the last frame
  bool halted = false;             ///< the referee sent HALT
};

/// Plays until HALT, duration_s, or idle_timeout_ms without frames. `config` gives
/// the strategy, limits and the team's controller (options.yellow_controller or
/// blue_controller, with its settings). Throws std::runtime_error when no frame
/// comes within start_timeout_ms.
ClientStats RunClient(const match::MatchConfig& config, const ClientOptions& options,
                      const std::function<void(const ClientStats&)>& progress = {});

}  // namespace sb::net
