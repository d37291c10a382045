// Pure decoder of one VLP-16 / Puck Hi-Res data packet (1206 bytes, wire-formats.md §1.2-§1.11)
// into PacketPoints: no I/O, no allocation, errors as values, bad blocks counted and skipped.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "drivers/velodyne/vlp16_calibration.hpp"
#include "lins/common/bytes.hpp"
#include "lins/common/expected.hpp"
#include "lins/common/lidar_types.hpp"

namespace lins {

enum class Vlp16Error : std::uint8_t {
  kWrongSize,            ///< payload is not 1206 (data) / 512 (position) bytes
  kTimestampOutOfRange,  ///< microseconds past the hour >= 3.6e9
  kNoValidBlocks,        ///< every block had a bad flag or an azimuth > 36000
};

[[nodiscard]] const char* to_string(Vlp16Error e) noexcept;

struct Vlp16DecoderOptions {
  LidarModel model = LidarModel::kVlp16;  ///< configured model; wins over the product-id byte
  float min_range_m = 0.4F;               ///< returns closer than this are dropped (counted)
  float max_range_m = 130.F;              ///< returns farther than this are dropped (counted)
};

/// The model a product-id byte names: 0x22 VLP-16 / Puck LITE, 0x24 Puck Hi-Res, 0x21 (the
/// HDL-32E code, sent by early VLP-16 firmware) VLP-16; nullopt for anything else.
[[nodiscard]] std::optional<LidarModel> vlp16_model_from_product_id(std::uint8_t id) noexcept;

/// What a packet said about itself besides its points.
struct Vlp16PacketInfo {
  std::uint8_t return_mode_byte = 0;
  std::uint8_t product_id = 0;
  bool return_mode_inferred = false;  ///< unknown mode byte: dual/single guessed from azimuth pairs
  bool legacy_product_id = false;  ///< 0x21: early firmware, geometry taken from the configuration
  bool product_mismatch = false;   ///< the byte names another (or no known) model than configured
};

/// Counters a caller keeps over many decode() results (the decoder itself is stateless).
struct Vlp16DecoderStats {
  std::uint64_t packets = 0;  ///< decoded successfully
  std::uint64_t wrong_size = 0;
  std::uint64_t bad_timestamp = 0;
  std::uint64_t no_valid_blocks = 0;
  std::uint64_t bad_blocks = 0;       ///< rejected blocks inside decoded packets
  std::uint64_t filtered_points = 0;  ///< zero / out-of-range returns
  std::uint64_t points = 0;
  std::uint64_t product_mismatch = 0;
  std::uint64_t inferred_return_mode = 0;

  void add(const Expected<Vlp16PacketInfo, Vlp16Error>& result, const PacketPoints& out) noexcept;
};

class Vlp16Decoder {
 public:
  explicit Vlp16Decoder(const Vlp16DecoderOptions& options);
  /// With an explicit calibration (e.g. from a calibration file) instead of the factory one.
  Vlp16Decoder(const Vlp16DecoderOptions& options, const Vlp16Calibration& calibration);

  /// Decodes one data packet into `out` (overwritten). Points of rejected blocks are absent and
  /// counted in out.bad_blocks; the good blocks of the same packet are kept.
  [[nodiscard]] Expected<Vlp16PacketInfo, Vlp16Error> decode(ByteSpan packet,
                                                             PacketPoints& out) const noexcept;

  [[nodiscard]] const Vlp16Calibration& calibration() const noexcept { return calibration_; }
  [[nodiscard]] LidarGeometry geometry(float nominal_rpm = 600.F) const noexcept {
    return vlp16_geometry(calibration_, nominal_rpm);
  }
  [[nodiscard]] const Vlp16DecoderOptions& options() const noexcept { return options_; }

  /// Largest plausible azimuth step per block period (110.592 us), in 0.01 deg: twice the step
  /// at the fastest 1200 rpm. Larger (or negative) steps are gaps/glitches, never interpolated.
  static constexpr std::uint32_t kMaxBlockStepCdeg = 160;

 private:
  struct LaserTerms {
    double cos_elevation = 1.0;
    double sin_elevation = 0.0;
    double vertical_offset_m = 0.0;
    std::uint8_t ring = 0;
  };
  struct Column;      // one firing pair: azimuth, rate, sin/cos
  struct BlockTable;  // flags and azimuths of the 12 blocks

  void decode_single(ByteSpan packet, const BlockTable& blocks, std::uint8_t flags,
                     PacketPoints& out) const noexcept;
  void decode_dual(ByteSpan packet, const BlockTable& blocks, PacketPoints& out) const noexcept;
  void emit(const Column& column, std::size_t record, std::uint16_t raw, std::uint8_t reflectivity,
            std::int32_t time_ns, std::uint8_t flags, PacketPoints& out) const noexcept;

  Vlp16DecoderOptions options_;
  Vlp16Calibration calibration_;
  std::array<LaserTerms, kVlp16Lasers> lasers_{};
  std::uint32_t min_raw_;  ///< inclusive range bounds in raw 2 mm units
  std::uint32_t max_raw_;
};

}  // namespace lins
