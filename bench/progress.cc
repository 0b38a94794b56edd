#include "bench/progress.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace sb::bench {

ProgressLine::ProgressLine(int total, const std::string& label)
    : ProgressLine(total, label, ::isatty(2) != 0) {}

ProgressLine::ProgressLine(int total, const std::string& label, bool enabled)
    : total_(total), label_(label), enabled_(enabled), start_(std::chrono::steady_clock::now()) {}

void ProgressLine::Tick(const std::string& note) {
  std::lock_guard<std::mutex> lock(mu_);
  ++done_;
  if (!enabled_) return;
  const double el =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = done_ > 0 ? el * (total_ - done_) / done_ : 0.0;
  std::fprintf(stderr, "\r[%d/%d] %s  %.0f s elapsed, eta %.0f s  %s\033[K", done_, total_,
               label_.c_str(), el, eta, note.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressLine::Finish() {
  std::lock_guard<std::mutex> lock(mu_);
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

long ResidentKb() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return -1;
  long kb = -1;
  char line[256];
  while (std::fgets(line, sizeof line, f)) {
    if (std::strncmp(line, "VmRSS:", 6) == 0) {
      kb = std::strtol(line + 6, nullptr, 10);
      break;
    }
  }
  std::fclose(f);
  return kb;
}

}  // namespace sb::bench
