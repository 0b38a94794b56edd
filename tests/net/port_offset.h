#pragma once
// A port offset no other net test on this machine holds, for as long as the object
// lives: an flock on /tmp/soccerbench-net-offset-N.lock (the same files as
// port_offset.py and serve_client_test.sh). A bind that succeeds proves nothing for
// the multicast ports, which receivers share (SO_REUSEADDR); the lock does, so two
// suites at once never play on one offset.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/file.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

namespace sb::net::test {

class PortOffset {
 public:
  // Offsets 2000..8990 step 10: serve's four ports at an offset are 10002..10004 and
  // 20011 plus it, so neighbours never overlap and the two port ranges never meet.
  static constexpr int kFirst = 2000, kLast = 8990, kStep = 10;

  PortOffset() {
    for (int off = kFirst; off <= kLast; off += kStep) {
      if (TryClaim(off)) return;
    }
    throw std::runtime_error("no free net test port offset in 2000..8990");
  }
  ~PortOffset() { ::close(fd_); }
  PortOffset(const PortOffset&) = delete;
  PortOffset& operator=(const PortOffset&) = delete;

  int value() const { return offset_; }

 private:
  bool TryClaim(int off) {
    const std::string path = "/tmp/soccerbench-net-offset-" + std::to_string(off) + ".lock";
    const int fd = ::open(path.c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) return false;  // another user's file: theirs
    ::fchmod(fd, 0666);        // best effort, so other users can lock it too
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0 || !CommandPortFree(20011 + off)) {
      ::close(fd);
      return false;
    }
    fd_ = fd;
    offset_ = off;
    return true;
  }

  // The one unicast port: a program that is not a test may hold it.
  static bool CommandPortFree(int port) {
    const int s = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (s < 0) return false;
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<unsigned short>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool ok = ::bind(s, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
    ::close(s);
    return ok;
  }

  int fd_ = -1;
  int offset_ = 0;
};

}  // namespace sb::net::test
