// Rs16Decoder: the stateful RS-LiDAR-16 stage. Holds the calibration (updated by DIFOP packets),
// the decode options and the counters; MSOP decoding itself is the pure decode_rs16_msop() (rs16_msop.hpp).
// No I/O, no threads, no allocation after construction.
#pragma once

#include <cstdint>
#include <vector>

#include "drivers/robosense/rs16_calibration.hpp"
#include "drivers/robosense/rs16_msop.hpp"
#include "drivers/robosense/rs16_difop.hpp"

namespace lins {

struct Rs16Stats {
  std::uint64_t msop_packets = 0;       ///< MSOP payloads offered
  std::uint64_t msop_decoded = 0;       ///< decoded (possibly with bad blocks)
  std::uint64_t msop_before_difop = 0;  ///< decoded before any DIFOP (fallback calibration)
  std::uint64_t wrong_size = 0;         ///< runts / oversize payloads (MSOP and DIFOP)
  std::uint64_t wrong_magic = 0;        ///< MSOP and DIFOP
  std::uint64_t helios_packets = 0;     ///< RS-Helios-16P MSOP seen and ignored
  std::uint64_t corrupt_timestamps = 0;
  std::uint64_t no_valid_blocks = 0;
  std::uint64_t bad_blocks = 0;       ///< summed over decoded packets
  std::uint64_t filtered_points = 0;  ///< summed over decoded packets
  std::uint64_t difop_packets = 0;    ///< DIFOP payloads offered
  std::uint64_t difop_decoded = 0;
  std::uint64_t difop_angle_tables_rejected = 0;  ///< unflashed / out of range: fallback kept
  std::uint64_t difop_corrupt_utc = 0;
  std::uint64_t calibration_changes = 0;  ///< times the angle table changed (geometry() changed)
};

/// What the RS-16 decoder is configured with (the front end fills it from lidar.*).
struct Rs16DecoderOptions {
  Rs16DecodeOptions decode;                  ///< range limits and timing
  std::vector<double> vertical_angles_deg;   ///< fallback table (packet order); empty = nominal
  double distance_resolution_m = 0.005;      ///< m per LSB: 0.005 or 0.01
};

class Rs16Decoder {
 public:
  /// Throws std::invalid_argument for bad vertical angles or distance resolution.
  explicit Rs16Decoder(const Rs16DecoderOptions& options);

  /// Decodes one MSOP payload (port 6699) into `out` and updates the counters.
  [[nodiscard]] Expected<Rs16MsopResult, Rs16Error> decode_msop(ByteSpan payload,
                                                                PacketPoints& out) noexcept;
  /// Decodes one DIFOP payload (port 7788) and applies it to the calibration.
  [[nodiscard]] Expected<Rs16DifopApplied, Rs16Error> process_difop(ByteSpan payload) noexcept;

  [[nodiscard]] const Rs16Calibration& calibration() const noexcept { return calibration_; }
  [[nodiscard]] const Rs16DecodeOptions& options() const noexcept { return options_; }
  [[nodiscard]] LidarGeometry geometry() const noexcept {
    return calibration_.geometry(options_.timing);
  }
  [[nodiscard]] const Rs16Stats& stats() const noexcept { return stats_; }
  /// The last decoded DIFOP (valid when stats().difop_decoded > 0).
  [[nodiscard]] const Rs16DeviceInfo& device_info() const noexcept { return device_info_; }

 private:
  void count_error(Rs16Error e) noexcept;

  Rs16Calibration calibration_;
  Rs16DecodeOptions options_;
  Rs16Stats stats_;
  Rs16DeviceInfo device_info_;
};

}  // namespace lins
