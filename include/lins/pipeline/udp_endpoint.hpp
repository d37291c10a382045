// "host:port" / "[v6addr]:port" parsing and resolution for the pose stream (start-up only).
#pragma once

#include <netinet/in.h>
#include <sys/socket.h>

#include <cstdint>
#include <string>
#include <string_view>

namespace lins::pipeline {

struct UdpEndpoint {
  sockaddr_storage address{};
  socklen_t length = 0;
  int family = AF_INET;
  bool multicast = false;
  std::string text;  ///< as configured, for logs

  [[nodiscard]] const sockaddr* sockaddr_ptr() const noexcept {
    return reinterpret_cast<const sockaddr*>(&address);
  }
  [[nodiscard]] std::uint16_t port() const noexcept;
};

/// Splits "host:port" or "[v6]:port"; throws std::invalid_argument naming the text.
void split_host_port(std::string_view text, std::string& host, std::uint16_t& port);

/// Resolves numerically first, then via getaddrinfo (start-up only); throws std::runtime_error.
/// An empty host means the wildcard address (for binding).
[[nodiscard]] UdpEndpoint resolve_udp_endpoint(std::string_view text);

}  // namespace lins::pipeline
