// Pure link-layer / IPv4 / UDP parsing of one captured frame (no I/O, no allocation).
// Used by PcapSource; kept apart so it can be tested and fuzzed on its own.
#pragma once

#include <cstdint>

#include "lins/common/bytes.hpp"

namespace lins::io {

enum class LinkLayer : std::uint8_t { kEthernet, kLinuxSll, kLinuxSll2, kRawIpv4 };

enum class FrameResult : std::uint8_t {
  kUdp,        ///< a complete IPv4/UDP datagram
  kUnrelated,  ///< not IPv4/UDP (ARP, IPv6, TCP, ...)
  kFragment,   ///< an IPv4 fragment (not reassembled)
  kTruncated,  ///< the capture holds fewer bytes than the headers claim
  kMalformed,  ///< inconsistent header fields (bad IHL, UDP length < 8, ...)
};

struct UdpDatagram {
  std::uint32_t src_ip = 0;  ///< host order
  std::uint32_t dst_ip = 0;
  std::uint16_t src_port = 0;
  std::uint16_t dst_port = 0;
  ByteSpan payload;  ///< points into the frame
};

/// Parses `frame` (captured bytes only; never reads past its end).
[[nodiscard]] FrameResult parse_udp_frame(LinkLayer link, ByteSpan frame,
                                          UdpDatagram& out) noexcept;

}  // namespace lins::io
