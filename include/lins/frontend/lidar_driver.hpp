// The one lidar-driver interface of linsd, lins-decode and lins-record: a data packet decoded
// into points, an auxiliary packet (Velodyne position / RS-16 DIFOP) checked and applied, the
// sensor geometry. make_lidar_driver() picks the VLP-16 / Puck Hi-Res or the RS-16 decoder from
// lidar.model; classify_lidar_port() is the one rule for which port a datagram belongs to.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "drivers/robosense/rs16_decoder.hpp"
#include "drivers/velodyne/vlp16_decoder.hpp"
#include "lins/common/bytes.hpp"
#include "lins/common/lidar_types.hpp"
#include "lins/core/config.hpp"
#include "lins/io/source.hpp"

namespace lins {

enum class LidarPort : std::uint8_t {
  kData,   ///< lidar.port (or no port: a datagram without UDP header information)
  kAux,    ///< lidar.aux_port when it differs from lidar.port
  kOther,  ///< any other port: not the lidar's
};

[[nodiscard]] LidarPort classify_lidar_port(const LidarConfig& config,
                                            std::uint16_t dst_port) noexcept;

class LidarDriver {
 public:
  virtual ~LidarDriver() = default;

  /// Decodes one data-port payload into `out` (overwritten); false = rejected by the decoder.
  [[nodiscard]] virtual bool decode(ByteSpan payload, PacketPoints& out) noexcept = 0;
  /// One aux-port payload: true when it is a well-formed position packet (Velodyne,
  /// wire-formats.md §1.9) / DIFOP (RS-16, applied to the calibration, §2.5).
  [[nodiscard]] virtual bool process_aux(ByteSpan payload) noexcept = 0;
  /// The geometry of the current calibration (RS-16: changes when a DIFOP table arrives).
  [[nodiscard]] virtual LidarGeometry geometry() const noexcept = 0;
  /// Velodyne: the product-id byte of the last decoded packet; RS-16: nullopt.
  [[nodiscard]] virtual std::optional<std::uint8_t> product_id() const noexcept = 0;
  [[nodiscard]] LidarModel model() const noexcept { return model_; }

 protected:
  explicit LidarDriver(LidarModel model) noexcept : model_(model) {}
  LidarDriver(const LidarDriver&) = default;
  LidarDriver& operator=(const LidarDriver&) = default;

 private:
  LidarModel model_;
};

/// What one datagram was, by its port and the driver's verdict.
enum class LidarDatagram : std::uint8_t { kData, kBadData, kAux, kBadAux, kOtherPort };

/// The one dispatch of a datagram: classify_lidar_port(), then decode() into `out` (data port) or
/// process_aux() (aux port); other ports are left alone.
[[nodiscard]] LidarDatagram decode_lidar_datagram(LidarDriver& driver, const LidarConfig& config,
                                                  const io::SourceRecord& record,
                                                  PacketPoints& out) noexcept;

/// lidar.model / min_range / max_range mapped onto each decoder's own options.
[[nodiscard]] Vlp16DecoderOptions vlp16_decoder_options(const LidarConfig& config) noexcept;
[[nodiscard]] Rs16DecoderOptions rs16_decoder_options(const LidarConfig& config);

/// The decoder lidar.model names. Throws std::invalid_argument (start-up) for a bad RS-16
/// calibration fallback (lidar.vertical_angles_deg, lidar.rs16_distance_resolution).
[[nodiscard]] std::unique_ptr<LidarDriver> make_lidar_driver(const LidarConfig& config);

}  // namespace lins
