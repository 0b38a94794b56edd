#include "net/udp.h"

#include <stdexcept>
#include <vector>

#include <asio.hpp>

#include "net/codec.h"

namespace sb::net {
namespace {

asio::ip::address ParseAddress(const std::string& text, const char* field) {
  asio::error_code ec;
  const auto a = asio::ip::make_address(text, ec);
  if (ec || !a.is_v4()) {
    throw std::invalid_argument(std::string(field) + ": '" + text + "' is not an IPv4 address");
  }
  return a;
}

void CheckPort(int port, int offset, const char* field) {
  const long p = static_cast<long>(port) + offset;
  if (p < 1 || p > 65535) {
    throw std::invalid_argument(std::string(field) + ": port " + std::to_string(port) +
                                " + offset " + std::to_string(offset) + " is outside 1..65535");
  }
}

std::string Where(const std::string& addr, int port) { return addr + ":" + std::to_string(port); }

}  // namespace

void Endpoints::Validate() const {
  ParseAddress(interface_addr, "interface");
  ParseAddress(vision_addr, "vision address");
  ParseAddress(command_addr, "command address");
  ParseAddress(referee_addr, "referee address");
  ParseAddress(placement_addr, "placement address");
  CheckPort(vision_port, port_offset, "vision port");
  CheckPort(command_port, port_offset, "command port");
  CheckPort(referee_port, port_offset, "referee port");
  CheckPort(placement_port, port_offset, "placement port");
}

struct UdpSender::Impl {
  asio::io_context io;
  asio::ip::udp::socket socket{io};
  asio::ip::udp::endpoint dest;
};

UdpSender::UdpSender(const std::string& addr, int port, const std::string& interface_addr)
    : impl_(std::make_unique<Impl>()) {
  const auto a = ParseAddress(addr, "address");
  impl_->dest = {a, static_cast<unsigned short>(port)};
  try {
    impl_->socket.open(asio::ip::udp::v4());
    if (a.is_multicast()) {
      impl_->socket.set_option(asio::ip::multicast::outbound_interface(
          ParseAddress(interface_addr, "interface").to_v4()));
      impl_->socket.set_option(asio::ip::multicast::enable_loopback(true));
      impl_->socket.set_option(asio::ip::multicast::hops(1));
    }
  } catch (const asio::system_error& e) {
    throw std::runtime_error("udp send " + Where(addr, port) + ": " + e.what());
  }
}

UdpSender::~UdpSender() = default;

bool UdpSender::Send(const std::string& bytes) {
  asio::error_code ec;
  impl_->socket.send_to(asio::buffer(bytes), impl_->dest, 0, ec);
  return !ec;
}

struct UdpReceiver::Impl {
  asio::io_context io;
  asio::ip::udp::socket socket{io};
  std::vector<char> buffer = std::vector<char>(kMaxDatagramBytes + 1);
  asio::ip::udp::endpoint from;
};

UdpReceiver::UdpReceiver(const std::string& addr, int port, const std::string& interface_addr)
    : impl_(std::make_unique<Impl>()) {
  const auto a = ParseAddress(addr, "address");
  const auto ifc = ParseAddress(interface_addr, "interface");
  auto& s = impl_->socket;
  try {
    s.open(asio::ip::udp::v4());
    if (a.is_multicast()) {
      // Bound to the group, so only that group's datagrams arrive; shared port.
      s.set_option(asio::ip::udp::socket::reuse_address(true));
      s.bind({a, static_cast<unsigned short>(port)});
      s.set_option(asio::ip::multicast::join_group(a.to_v4(), ifc.to_v4()));
    } else {
      s.bind({a, static_cast<unsigned short>(port)});
    }
    s.non_blocking(true);
  } catch (const asio::system_error& e) {
    throw std::runtime_error("udp receive " + Where(addr, port) + ": " + e.what());
  }
}

UdpReceiver::~UdpReceiver() = default;

std::optional<std::string> UdpReceiver::Poll() {
  asio::error_code ec;
  const std::size_t n = impl_->socket.receive_from(asio::buffer(impl_->buffer), impl_->from, 0, ec);
  if (ec) return std::nullopt;  // would block, or a transient error: nothing to read
  return std::string(impl_->buffer.data(), n);
}

std::optional<std::string> UdpReceiver::Receive(std::chrono::microseconds timeout) {
  if (auto d = Poll()) return d;
  // Wait for readability with a deadline, then read without blocking.
  auto& io = impl_->io;
  bool ready = false;
  impl_->socket.async_wait(asio::ip::udp::socket::wait_read,
                           [&](const asio::error_code& ec) { ready = !ec; });
  io.restart();
  io.run_for(timeout);
  if (!ready) {
    impl_->socket.cancel();
    io.restart();
    io.run();  // completes the cancelled wait
  }
  return Poll();
}

}  // namespace sb::net
