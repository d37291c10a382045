#include "lins/pipeline/udp_endpoint.hpp"

#include <arpa/inet.h>
#include <netdb.h>

#include <charconv>
#include <cstring>
#include <stdexcept>

namespace lins::pipeline {

std::uint16_t UdpEndpoint::port() const noexcept {
  if (family == AF_INET6) {
    return ntohs(reinterpret_cast<const sockaddr_in6*>(&address)->sin6_port);
  }
  return ntohs(reinterpret_cast<const sockaddr_in*>(&address)->sin_port);
}

void split_host_port(std::string_view text, std::string& host, std::uint16_t& port) {
  std::string_view h;
  std::string_view p;
  if (!text.empty() && text.front() == '[') {
    const auto close = text.find(']');
    if (close == std::string_view::npos || close + 1 >= text.size() || text[close + 1] != ':') {
      throw std::invalid_argument("bad endpoint '" + std::string(text) + "': expected [addr]:port");
    }
    h = text.substr(1, close - 1);
    p = text.substr(close + 2);
  } else {
    const auto colon = text.rfind(':');
    if (colon == std::string_view::npos) {
      throw std::invalid_argument("bad endpoint '" + std::string(text) + "': expected host:port");
    }
    h = text.substr(0, colon);
    p = text.substr(colon + 1);
  }
  unsigned value = 0;
  const auto [ptr, ec] = std::from_chars(p.data(), p.data() + p.size(), value);
  if (ec != std::errc() || ptr != p.data() + p.size() || value == 0 || value > 65535) {
    throw std::invalid_argument("bad endpoint '" + std::string(text) + "': port must be 1..65535");
  }
  host = std::string(h);
  port = static_cast<std::uint16_t>(value);
}

UdpEndpoint resolve_udp_endpoint(std::string_view text) {
  std::string host;
  std::uint16_t port = 0;
  split_host_port(text, host, port);
  UdpEndpoint ep;
  ep.text = std::string(text);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  hints.ai_flags = host.empty() ? AI_PASSIVE : 0;
  addrinfo* result = nullptr;
  const std::string service = std::to_string(port);
  const int rc =
      getaddrinfo(host.empty() ? nullptr : host.c_str(), service.c_str(), &hints, &result);
  if (rc != 0 || result == nullptr) {
    throw std::runtime_error("cannot resolve '" + ep.text + "': " + gai_strerror(rc));
  }
  std::memcpy(&ep.address, result->ai_addr, result->ai_addrlen);
  ep.length = static_cast<socklen_t>(result->ai_addrlen);
  ep.family = result->ai_family;
  freeaddrinfo(result);
  if (ep.family == AF_INET) {
    const auto a = ntohl(reinterpret_cast<const sockaddr_in*>(&ep.address)->sin_addr.s_addr);
    ep.multicast = (a >> 28U) == 0xEU;  // 224.0.0.0/4
  } else if (ep.family == AF_INET6) {
    ep.multicast = reinterpret_cast<const sockaddr_in6*>(&ep.address)->sin6_addr.s6_addr[0] == 0xFF;
  }
  return ep;
}

}  // namespace lins::pipeline
