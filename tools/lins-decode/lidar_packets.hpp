// The lidar side of lins-decode: the daemon's LidarDriver (lins/frontend) and port rule,
// keeping the counters the summary prints.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <utility>

#include "lins/common/lidar_types.hpp"
#include "lins/core/config.hpp"
#include "lins/frontend/lidar_driver.hpp"
#include "lins/io/source.hpp"

namespace lins::tools {

struct LidarDecodeCounts {
  std::uint64_t data_packets = 0;   ///< decoded data packets
  std::uint64_t aux_packets = 0;    ///< position (Velodyne) / DIFOP (RS-16) packets
  std::uint64_t decode_errors = 0;  ///< data or aux packets the decoder rejected
  std::uint64_t bad_blocks = 0;
  std::uint64_t filtered_points = 0;
  std::uint64_t points = 0;
  std::map<std::uint16_t, std::uint64_t> other_ports;  ///< datagrams to neither port, per port
  std::optional<std::uint8_t> product_id;  ///< Velodyne product-id byte last seen
  ReturnMode return_mode = ReturnMode::kUnknown;
};

class LidarPacketDecoder {
 public:
  explicit LidarPacketDecoder(const LidarConfig& config);

  enum class Kind : std::uint8_t { kData, kAux, kRejected, kOtherPort };
  /// Decodes a datagram from the data port into `out`, or consumes an aux-port datagram;
  /// datagrams to any other port are only counted (per port).
  Kind decode(const io::SourceRecord& rec, PacketPoints& out);

  [[nodiscard]] LidarGeometry geometry() const noexcept { return driver_->geometry(); }
  [[nodiscard]] const LidarDecodeCounts& counts() const noexcept { return counts_; }
  [[nodiscard]] LidarModel model() const noexcept { return config_.model; }
  [[nodiscard]] std::pair<std::uint16_t, std::uint16_t> ports() const noexcept {
    return {config_.port, config_.aux_port};
  }

 private:
  LidarConfig config_;
  std::unique_ptr<LidarDriver> driver_;
  LidarDecodeCounts counts_;
};

}  // namespace lins::tools
