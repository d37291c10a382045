// Byte-level builders for test frames, written independently of PcapWriter so the reader
// is checked against hand-laid bytes (link headers, VLAN tags, IPv4 options, fragments).
#pragma once

#include <spdlog/sinks/ostream_sink.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "lins/io/log.hpp"

namespace lins::io::test {

using Bytes = std::vector<std::uint8_t>;

inline void put_be16(Bytes& b, std::uint16_t v) {
  b.push_back(static_cast<std::uint8_t>(v >> 8U));
  b.push_back(static_cast<std::uint8_t>(v));
}
inline void put_be32(Bytes& b, std::uint32_t v) {
  put_be16(b, static_cast<std::uint16_t>(v >> 16U));
  put_be16(b, static_cast<std::uint16_t>(v));
}
inline void append(Bytes& b, const Bytes& tail) {
  b.insert(b.end(), tail.begin(), tail.end());
}

struct IpSpec {
  std::uint32_t src = 0xC0A801C9;  // 192.168.1.201
  std::uint32_t dst = 0xC0A801FF;
  std::uint8_t protocol = 17;
  std::uint16_t flags_fragment = 0;
  std::size_t option_words = 0;  // IHL = 5 + option_words
};

/// IPv4 header (checksum left 0: readers must not depend on it) + UDP header + payload.
inline Bytes ipv4_udp(const IpSpec& ip, std::uint16_t sport, std::uint16_t dport,
                      const Bytes& payload) {
  Bytes b;
  const std::size_t ihl = 5 + ip.option_words;
  b.push_back(static_cast<std::uint8_t>(0x40 | ihl));
  b.push_back(0);
  put_be16(b, static_cast<std::uint16_t>(ihl * 4 + 8 + payload.size()));
  put_be16(b, 0x1234);
  put_be16(b, ip.flags_fragment);
  b.push_back(64);
  b.push_back(ip.protocol);
  put_be16(b, 0);
  put_be32(b, ip.src);
  put_be32(b, ip.dst);
  for (std::size_t i = 0; i < ip.option_words; ++i) put_be32(b, 0x01010101);  // NOP options
  put_be16(b, sport);
  put_be16(b, dport);
  put_be16(b, static_cast<std::uint16_t>(8 + payload.size()));
  put_be16(b, 0);
  append(b, payload);
  return b;
}

/// Ethernet header with the given VLAN tag protocol ids (outermost first).
inline Bytes ethernet(const std::vector<std::uint16_t>& tags, std::uint16_t type, const Bytes& l3) {
  Bytes b = {0x01, 0x00, 0x5e, 0x00, 0x00, 0x01, 0x60, 0x76, 0x88, 0x00, 0x00, 0x01};
  for (const auto tpid : tags) {
    put_be16(b, tpid);
    put_be16(b, 0x0064);  // VLAN 100
  }
  put_be16(b, type);
  append(b, l3);
  return b;
}

/// Linux cooked capture v1 (16 bytes).
inline Bytes linux_sll(std::uint16_t protocol, const Bytes& l3) {
  Bytes b;
  put_be16(b, 0);  // packet to us
  put_be16(b, 1);  // ARPHRD_ETHER
  put_be16(b, 6);
  for (std::uint8_t v : {0x60, 0x76, 0x88, 0x00, 0x00, 0x01, 0x00, 0x00}) b.push_back(v);
  put_be16(b, protocol);
  append(b, l3);
  return b;
}

/// Linux cooked capture v2 (20 bytes).
inline Bytes linux_sll2(std::uint16_t protocol, const Bytes& l3) {
  Bytes b;
  put_be16(b, protocol);
  put_be16(b, 0);
  put_be32(b, 3);  // interface index
  put_be16(b, 1);  // ARPHRD_ETHER
  b.push_back(0);  // packet to us
  b.push_back(6);
  for (std::uint8_t v : {0x60, 0x76, 0x88, 0x00, 0x00, 0x01, 0x00, 0x00}) b.push_back(v);
  append(b, l3);
  return b;
}

inline Bytes pattern(std::size_t n, std::uint8_t seed) {
  Bytes b(n);
  for (std::size_t i = 0; i < n; ++i) b[i] = static_cast<std::uint8_t>(seed + i * 7);
  return b;
}

inline void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

/// A fresh temporary directory per test, removed afterwards.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    path_ = std::filesystem::temp_directory_path() /
            ("lins_io_" + tag + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] std::filesystem::path file(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// Captures what the "io" logger prints while alive.
class LogCapture {
 public:
  LogCapture() : sink_(std::make_shared<spdlog::sinks::ostream_sink_mt>(out_)) {
    io_logger().sinks().push_back(sink_);
  }
  ~LogCapture() {
    auto& sinks = io_logger().sinks();
    std::erase(sinks, std::static_pointer_cast<spdlog::sinks::sink>(sink_));
  }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;
  [[nodiscard]] std::string text() const { return out_.str(); }

 private:
  std::ostringstream out_;
  std::shared_ptr<spdlog::sinks::ostream_sink_mt> sink_;
};

}  // namespace lins::io::test
