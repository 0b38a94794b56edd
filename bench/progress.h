#pragma once
// A progress line on stderr, drawn only when stderr is a terminal (so logs
// and pipes stay clean). Thread-safe.

#include <chrono>
#include <mutex>
#include <string>

namespace sb::bench {

/// "[k/N] ... eta" redrawn in place on stderr.
class ProgressLine {
 public:
  /// `enabled` defaults to isatty(2).
  explicit ProgressLine(int total, const std::string& label = "matches");
  /// Forces the line on or off (tests, --quiet).
  ProgressLine(int total, const std::string& label, bool enabled);
  /// Reports one more item done, with an optional short note.
  void Tick(const std::string& note = "");
  /// Ends the line (newline) if anything was drawn.
  void Finish();
  /// Whether the line is drawn.
  bool enabled() const { return enabled_; }

 private:
  int total_;
  int done_ = 0;
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
  std::mutex mu_;
};

/// This process's resident set size in kB (VmRSS of /proc/self/status), or -1 where
/// that is not available.
long ResidentKb();

}  // namespace sb::bench
