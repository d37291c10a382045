#include "udp_frame.hpp"

#include <cstddef>
#include <optional>

namespace lins::io {
namespace {

constexpr std::uint16_t kEtherTypeIpv4 = 0x0800;
constexpr std::uint16_t kEtherTypeVlan = 0x8100;  // 802.1Q
constexpr std::uint16_t kEtherTypeQinQ = 0x88A8;  // 802.1ad
constexpr std::uint16_t kEtherTypeQinQOld = 0x9100;
constexpr std::size_t kMaxVlanTags = 4;

// Ethernet: dst(6) src(6) ethertype(2).
constexpr std::size_t kEthTypeOffset = 12;
constexpr std::size_t kEthHeader = 14;
// Linux SLL: pkttype(2) hatype(2) halen(2) addr(8) protocol(2).
constexpr std::size_t kSllProtocolOffset = 14;
constexpr std::size_t kSllHeader = 16;
// Linux SLL2: protocol(2) reserved(2) ifindex(4) hatype(2) pkttype(1) halen(1) addr(8).
constexpr std::size_t kSll2ProtocolOffset = 0;
constexpr std::size_t kSll2Header = 20;
constexpr std::size_t kVlanTag = 4;  // TCI(2) + inner ethertype(2)

// IPv4 fields.
constexpr std::size_t kIpMinHeader = 20;
constexpr std::size_t kIpTotalLength = 2;
constexpr std::size_t kIpFlagsFragment = 6;
constexpr std::size_t kIpProtocol = 9;
constexpr std::size_t kIpSrc = 12;
constexpr std::size_t kIpDst = 16;
constexpr std::uint16_t kIpMoreFragments = 0x2000;
constexpr std::uint16_t kIpFragmentOffsetMask = 0x1FFF;
constexpr std::uint8_t kIpProtoUdp = 17;
// UDP fields.
constexpr std::size_t kUdpHeader = 8;
constexpr std::size_t kUdpSrcPort = 0;
constexpr std::size_t kUdpDstPort = 2;
constexpr std::size_t kUdpLength = 4;

struct L3 {
  std::size_t offset = 0;  // where the IPv4 header starts
  bool ipv4 = false;
};

// Skips VLAN tags after an ethertype field at `type_offset`; returns the payload offset.
std::optional<L3> skip_vlan(ByteSpan f, std::size_t type_offset) {
  std::size_t off = type_offset;
  for (std::size_t tags = 0; tags <= kMaxVlanTags; ++tags) {
    if (f.size() < off + 2) return std::nullopt;
    const auto type = load_be<std::uint16_t>(f, off);
    if (type != kEtherTypeVlan && type != kEtherTypeQinQ && type != kEtherTypeQinQOld) {
      return L3{off + 2, type == kEtherTypeIpv4};
    }
    off += kVlanTag;
  }
  return L3{off, false};  // more tags than any real network uses: unrelated
}

std::optional<L3> find_ipv4(LinkLayer link, ByteSpan f) {
  switch (link) {
    case LinkLayer::kEthernet:
      if (f.size() < kEthHeader) return std::nullopt;
      return skip_vlan(f, kEthTypeOffset);
    case LinkLayer::kLinuxSll:
      if (f.size() < kSllHeader) return std::nullopt;
      return skip_vlan(f, kSllProtocolOffset);
    case LinkLayer::kLinuxSll2: {
      if (f.size() < kSll2Header) return std::nullopt;
      const auto type = load_be<std::uint16_t>(f, kSll2ProtocolOffset);
      if (type == kEtherTypeVlan || type == kEtherTypeQinQ || type == kEtherTypeQinQOld) {
        // The tag sits at the start of the payload: TCI(2) + inner type(2).
        if (f.size() < kSll2Header + kVlanTag) return std::nullopt;
        return skip_vlan(f, kSll2Header + 2);
      }
      return L3{kSll2Header, type == kEtherTypeIpv4};
    }
    case LinkLayer::kRawIpv4:
      if (f.empty()) return std::nullopt;
      return L3{0, (f[0] >> 4U) == 4};
  }
  return std::nullopt;
}

FrameResult parse_ipv4_udp(ByteSpan ip, UdpDatagram& out) {
  if (ip.size() < kIpMinHeader) return FrameResult::kTruncated;
  if ((ip[0] >> 4U) != 4) return FrameResult::kUnrelated;
  const std::size_t ihl = static_cast<std::size_t>(ip[0] & 0x0FU) * 4;  // options included
  const std::size_t total = load_be<std::uint16_t>(ip, kIpTotalLength);
  if (ihl < kIpMinHeader || (total != 0 && total < ihl)) return FrameResult::kMalformed;
  if (ip[kIpProtocol] != kIpProtoUdp) return FrameResult::kUnrelated;
  const auto frag = load_be<std::uint16_t>(ip, kIpFlagsFragment);
  if ((frag & kIpMoreFragments) != 0 || (frag & kIpFragmentOffsetMask) != 0) {
    return FrameResult::kFragment;
  }
  if (ip.size() < ihl + kUdpHeader) return FrameResult::kTruncated;
  const ByteSpan udp = ip.subspan(ihl);
  const std::size_t udp_len = load_be<std::uint16_t>(udp, kUdpLength);
  // total == 0: a segmentation-offloaded capture; trust the UDP length alone.
  if (udp_len < kUdpHeader || (total != 0 && udp_len > total - ihl)) {
    return FrameResult::kMalformed;
  }
  if (udp.size() < udp_len) return FrameResult::kTruncated;
  out.src_ip = load_be<std::uint32_t>(ip, kIpSrc);
  out.dst_ip = load_be<std::uint32_t>(ip, kIpDst);
  out.src_port = load_be<std::uint16_t>(udp, kUdpSrcPort);
  out.dst_port = load_be<std::uint16_t>(udp, kUdpDstPort);
  out.payload = udp.subspan(kUdpHeader, udp_len - kUdpHeader);
  return FrameResult::kUdp;
}

}  // namespace

FrameResult parse_udp_frame(LinkLayer link, ByteSpan frame, UdpDatagram& out) noexcept {
  const auto l3 = find_ipv4(link, frame);
  if (!l3) return FrameResult::kTruncated;
  if (!l3->ipv4) return FrameResult::kUnrelated;
  return parse_ipv4_udp(frame.subspan(l3->offset), out);
}

}  // namespace lins::io
