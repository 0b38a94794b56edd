#pragma once
// UDP through Asio: multicast senders and receivers bound to one interface
// (loopback by default), and the FIRASim / VSSReferee addresses and ports.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace sb::net {

/// Where each stream goes. Defaults are FIRASim's and VSSReferee's; `port_offset`
/// shifts every port so several instances run side by side.
struct Endpoints {
  std::string interface_addr = "127.0.0.1";  ///< multicast interface and unicast bind address
  std::string vision_addr = "224.0.0.1";     ///< Environment, sim -> teams
  int vision_port = 10002;
  std::string command_addr = "127.0.0.1";  ///< Packet (commands, replacement), teams -> sim
  int command_port = 20011;
  std::string referee_addr = "224.5.23.2";  ///< VSSRef_Command, referee -> teams
  int referee_port = 10003;
  std::string placement_addr = "224.5.23.2";  ///< VSSRef_Placement, teams -> referee
  int placement_port = 10004;
  int port_offset = 0;  ///< added to every port

  /// Throws std::invalid_argument naming the field for a bad address or a port
  /// outside 1..65535 after the offset.
  void Validate() const;
};

/// Sends datagrams to one address:port. A multicast destination goes out on the
/// interface with loop on and TTL 1, so it stays on the machine by default.
class UdpSender {
 public:
  /// Throws std::runtime_error naming the address on a socket error.
  UdpSender(const std::string& addr, int port, const std::string& interface_addr);
  ~UdpSender();
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;
  /// Sends one datagram; false when the kernel refused it (counted by the caller).
  bool Send(const std::string& bytes);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Receives datagrams on one address:port. A multicast address is joined on the
/// interface (the port can be shared by several receivers); a unicast one is bound.
class UdpReceiver {
 public:
  /// Throws std::runtime_error naming the address on a socket error (port in use).
  UdpReceiver(const std::string& addr, int port, const std::string& interface_addr);
  ~UdpReceiver();
  UdpReceiver(const UdpReceiver&) = delete;
  UdpReceiver& operator=(const UdpReceiver&) = delete;
  /// The next datagram, waiting at most `timeout`; nullopt when none came. A
  /// datagram longer than the buffer is returned truncated to kMaxDatagramBytes + 1
  /// bytes, so the decoder refuses it as oversized.
  std::optional<std::string> Receive(std::chrono::microseconds timeout);
  /// The next datagram if one is queued, without waiting.
  std::optional<std::string> Poll();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sb::net
