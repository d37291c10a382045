#include "drivers/velodyne/vlp16_decoder.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "drivers/velodyne/vlp16_packet_layout.hpp"
#include "drivers/velodyne/vlp16_timing.hpp"

namespace lins {

namespace L = vlp16_layout;

namespace {

constexpr double kCdegToRad = std::numbers::pi / 18000.0;
constexpr std::size_t kBlocks = kVlp16Blocks;

using BlockFlags = std::array<bool, kBlocks>;
using Azimuths = std::array<std::uint16_t, kBlocks>;

/// Raw block azimuth; exactly 36000 (sent by real sensors at the wrap: the VeloView capture has
/// 35920, 36000, 80) is read as 0. Anything above stays invalid (>= kAzimuthLimit).
inline std::uint16_t block_azimuth(ByteSpan packet, std::size_t block) noexcept {
  const auto raw = load_le<std::uint16_t>(packet, L::block_offset(block) + L::kBlockAzimuthOffset);
  return raw == L::kAzimuthLimit ? std::uint16_t{0} : raw;
}

/// sin/cos of a small angle (|x| < 0.03 rad here) by Taylor series; error < 1e-14.
inline void small_angle_sincos(double x, double& s, double& c) noexcept {
  const double x2 = x * x;
  s = x * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0));
  c = 1.0 - x2 / 2.0 * (1.0 - x2 / 12.0 * (1.0 - x2 / 30.0));
}

/// Azimuth step (0.01 deg) from column k to k+1, mod 36000, when both exist and it is plausible.
std::optional<std::uint32_t> column_step(const Azimuths& az, const BlockFlags& valid, std::size_t k,
                                         std::size_t n) noexcept {
  if (k + 1 >= n || !valid[k] || !valid[k + 1]) {
    return std::nullopt;
  }
  const std::uint32_t step = (static_cast<std::uint32_t>(az[k + 1]) + 36000U - az[k]) % 36000U;
  if (step > Vlp16Decoder::kMaxBlockStepCdeg) {
    return std::nullopt;  // gap (restricted FOV, glitch, backwards jump): never interpolate across
  }
  return step;
}

/// Per-column rate in 0.01 deg per block period (§1.7): the step to the next column; for the last
/// column the previous step; otherwise (next column missing or a glitch) the packet-wide rate.
std::array<double, kBlocks> column_rates(const Azimuths& az, const BlockFlags& valid,
                                         std::size_t n) noexcept {
  std::array<std::optional<std::uint32_t>, kBlocks> steps{};
  std::uint32_t sum = 0;
  std::uint32_t count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    steps[k] = column_step(az, valid, k, n);
    if (steps[k]) {
      sum += *steps[k];
      ++count;
    }
  }
  const double packet_rate = count > 0 ? static_cast<double>(sum) / count : 0.0;
  std::array<double, kBlocks> rates{};
  for (std::size_t k = 0; k < n; ++k) {
    if (steps[k]) {
      rates[k] = *steps[k];
    } else if (k + 1 == n && k > 0 && steps[k - 1]) {
      rates[k] = *steps[k - 1];
    } else {
      rates[k] = packet_rate;
    }
  }
  return rates;
}

/// Dual mode when every pair of valid blocks 2k / 2k+1 shares its azimuth (used only when the
/// return-mode byte is not one of 0x37/0x38/0x39, e.g. firmware without factory bytes).
bool looks_dual(const Azimuths& az, const BlockFlags& valid) noexcept {
  std::size_t pairs = 0;
  for (std::size_t k = 0; k + 1 < kBlocks; k += 2) {
    if (valid[k] && valid[k + 1]) {
      if (az[k] != az[k + 1]) {
        return false;
      }
      ++pairs;
    }
  }
  return pairs > 0;
}

/// A range bound in raw 2 mm units, inclusive; the float option is rounded to the nearest
/// 0.001 raw unit first so that e.g. 0.4F keeps a 0.400 m return.
std::uint32_t range_to_raw(float metres, bool lower) noexcept {
  if (!(metres > 0.F)) {
    return 0U;  // a non-positive upper bound drops everything (config error, visible in counts)
  }
  const double raw = std::round(static_cast<double>(metres) / L::kDistanceUnitM * 1000.0) / 1000.0;
  if (raw >= 65535.0) {
    return 65535U;
  }
  return static_cast<std::uint32_t>(lower ? std::ceil(raw) : std::floor(raw));
}

}  // namespace

struct Vlp16Decoder::Column {
  double azimuth_cdeg = 0.0;
  double rate_cdeg = 0.0;  ///< per block period (110.592 us)
  double cos_azimuth = 1.0;
  double sin_azimuth = 0.0;

  Column(std::uint16_t azimuth, double rate) noexcept
      : azimuth_cdeg(azimuth),
        rate_cdeg(rate),
        cos_azimuth(std::cos(azimuth * kCdegToRad)),
        sin_azimuth(std::sin(azimuth * kCdegToRad)) {}
};

const char* to_string(Vlp16Error e) noexcept {
  switch (e) {
    case Vlp16Error::kWrongSize:
      return "wrong payload size";
    case Vlp16Error::kTimestampOutOfRange:
      return "timestamp past one hour";
    case Vlp16Error::kNoValidBlocks:
      return "no valid data block";
  }
  return "unknown";
}

std::optional<LidarModel> vlp16_model_from_product_id(std::uint8_t id) noexcept {
  switch (id) {
    case L::kProductVlp16:
    case L::kProductHdl32OrEarlyVlp16:
      return LidarModel::kVlp16;
    case L::kProductPuckHiRes:
      return LidarModel::kVlp16HiRes;
    default:
      return std::nullopt;
  }
}

void Vlp16DecoderStats::add(const Expected<Vlp16PacketInfo, Vlp16Error>& result,
                            const PacketPoints& out) noexcept {
  if (!result) {
    wrong_size += result.error() == Vlp16Error::kWrongSize ? 1U : 0U;
    bad_timestamp += result.error() == Vlp16Error::kTimestampOutOfRange ? 1U : 0U;
    no_valid_blocks += result.error() == Vlp16Error::kNoValidBlocks ? 1U : 0U;
    return;
  }
  ++packets;
  bad_blocks += out.bad_blocks;
  filtered_points += out.filtered_points;
  points += out.count;
  product_mismatch += result->product_mismatch ? 1U : 0U;
  inferred_return_mode += result->return_mode_inferred ? 1U : 0U;
}

Vlp16Decoder::Vlp16Decoder(const Vlp16DecoderOptions& options)
    : Vlp16Decoder(options, vlp16_factory_calibration(options.model)) {}

Vlp16Decoder::Vlp16Decoder(const Vlp16DecoderOptions& options, const Vlp16Calibration& calibration)
    : options_(options),
      calibration_(calibration),
      min_raw_(range_to_raw(options.min_range_m, true)),
      max_raw_(range_to_raw(options.max_range_m, false)) {
  for (std::size_t id = 0; id < kVlp16Lasers; ++id) {
    const auto& laser = calibration_.lasers[id];
    lasers_[id] = {std::cos(laser.elevation_rad), std::sin(laser.elevation_rad),
                   laser.vertical_offset_m, laser.ring};
  }
}

/// Flags and azimuths of the 12 blocks, read once.
struct Vlp16Decoder::BlockTable {
  BlockFlags valid{};
  Azimuths azimuth{};
  std::uint16_t bad = 0;

  explicit BlockTable(ByteSpan packet) noexcept {
    for (std::size_t b = 0; b < kBlocks; ++b) {
      azimuth[b] = block_azimuth(packet, b);
      const auto flag = load_le<std::uint16_t>(packet, L::block_offset(b) + L::kBlockFlagOffset);
      valid[b] = flag == L::kBlockFlag && azimuth[b] < L::kAzimuthLimit;
      bad = static_cast<std::uint16_t>(bad + (valid[b] ? 0 : 1));
    }
  }
};

namespace {

/// Factory bytes -> info (product checks against the configured model) and the return mode.
ReturnMode classify_packet(ByteSpan packet, LidarModel configured, const Azimuths& az,
                           const BlockFlags& valid, Vlp16PacketInfo& info) noexcept {
  info.return_mode_byte = packet[L::kReturnModeOffset];
  info.product_id = packet[L::kProductIdOffset];
  const auto named = vlp16_model_from_product_id(info.product_id);
  info.legacy_product_id = info.product_id == L::kProductHdl32OrEarlyVlp16;
  info.product_mismatch = !named || (!info.legacy_product_id && *named != configured);
  switch (info.return_mode_byte) {
    case L::kReturnStrongest:
      return ReturnMode::kStrongest;
    case L::kReturnLast:
      return ReturnMode::kLast;
    case L::kReturnDual:
      return ReturnMode::kDual;
    default:
      info.return_mode_inferred = true;
      return looks_dual(az, valid) ? ReturnMode::kDual : ReturnMode::kUnknown;
  }
}

}  // namespace

Expected<Vlp16PacketInfo, Vlp16Error> Vlp16Decoder::decode(ByteSpan packet,
                                                           PacketPoints& out) const noexcept {
  if (packet.size() != L::kDataPacketSize) {
    return Unexpected{Vlp16Error::kWrongSize};
  }
  const std::uint32_t stamp = load_le<std::uint32_t>(packet, L::kTimestampOffset);
  if (stamp >= L::kMicrosPerHour) {
    return Unexpected{Vlp16Error::kTimestampOutOfRange};
  }
  const BlockTable blocks(packet);
  if (blocks.bad == kBlocks) {
    return Unexpected{Vlp16Error::kNoValidBlocks};
  }
  Vlp16PacketInfo info;
  const ReturnMode mode =
      classify_packet(packet, options_.model, blocks.azimuth, blocks.valid, info);
  out.model = options_.model;
  out.return_mode = mode;
  out.stamp = LidarStamp{LidarStamp::Kind::kMicrosPastHour, stamp, 0};
  out.count = 0;
  out.bad_blocks = blocks.bad;
  out.filtered_points = 0;
  const auto first = std::find(blocks.valid.begin(), blocks.valid.end(), true);
  const auto last = std::find(blocks.valid.rbegin(), blocks.valid.rend(), true);
  out.first_azimuth_cdeg = blocks.azimuth[static_cast<std::size_t>(first - blocks.valid.begin())];
  out.last_azimuth_cdeg =
      blocks.azimuth[kBlocks - 1 - static_cast<std::size_t>(last - blocks.valid.rbegin())];
  if (mode == ReturnMode::kDual) {
    out.duration_ns = kVlp16DualPacketPeriodNs;
    decode_dual(packet, blocks, out);
  } else {
    out.duration_ns = kVlp16SinglePacketPeriodNs;
    decode_single(packet, blocks, mode == ReturnMode::kLast ? kReturnLast : kReturnStrongest, out);
  }
  return info;
}

void Vlp16Decoder::decode_single(ByteSpan packet, const BlockTable& blocks, std::uint8_t flags,
                                 PacketPoints& out) const noexcept {
  const auto rates = column_rates(blocks.azimuth, blocks.valid, kBlocks);
  for (std::size_t b = 0; b < kBlocks; ++b) {
    if (!blocks.valid[b]) {
      continue;
    }
    const Column column(blocks.azimuth[b], rates[b]);
    for (std::size_t r = 0; r < kVlp16RecordsPerBlock; ++r) {
      const std::size_t at = L::record_offset(b, r);
      emit(column, r, load_le<std::uint16_t>(packet, at), packet[at + 2],
           kVlp16Timing.offset_ns(b, r, false), flags, out);
    }
  }
}

// Dual return (§1.8): blocks 2k (last) and 2k+1 (strongest) are the same firings; a return
// present in both with the same distance is emitted once, tagged with both flags.
void Vlp16Decoder::decode_dual(ByteSpan packet, const BlockTable& blocks,
                               PacketPoints& out) const noexcept {
  constexpr std::size_t kColumns = kBlocks / 2;
  const BlockFlags& valid = blocks.valid;
  Azimuths az{};  // per column: the last-return block's azimuth, else the strongest's
  BlockFlags column_valid{};
  for (std::size_t k = 0; k < kColumns; ++k) {
    az[k] = blocks.azimuth[valid[2 * k] ? 2 * k : 2 * k + 1];
    column_valid[k] = valid[2 * k] || valid[2 * k + 1];
  }
  const auto rates = column_rates(az, column_valid, kColumns);
  for (std::size_t k = 0; k < kColumns; ++k) {
    if (!column_valid[k]) {
      continue;
    }
    const Column column(az[k], rates[k]);
    const bool has_last = valid[2 * k];
    const bool has_strongest = valid[2 * k + 1];
    for (std::size_t r = 0; r < kVlp16RecordsPerBlock; ++r) {
      const std::size_t at_last = L::record_offset(2 * k, r);
      const std::size_t at_strong = L::record_offset(2 * k + 1, r);
      const auto raw_last = load_le<std::uint16_t>(packet, at_last);
      const auto raw_strong = load_le<std::uint16_t>(packet, at_strong);
      const std::int32_t t = kVlp16Timing.offset_ns(2 * k, r, true);
      if (has_last && has_strongest && raw_last == raw_strong) {
        emit(column, r, raw_last, packet[at_last + 2], t, kReturnLast | kReturnStrongest, out);
        continue;
      }
      if (has_last) {
        emit(column, r, raw_last, packet[at_last + 2], t, kReturnLast, out);
      }
      if (has_strongest) {
        emit(column, r, raw_strong, packet[at_strong + 2], t, kReturnStrongest, out);
      }
    }
  }
}

// x = d cos(w) cos(a), y = -d cos(w) sin(a), z = d sin(w) + vo (§1.10, manual's z += vo), with
// the azimuth a interpolated to the record's firing time (§1.7).
void Vlp16Decoder::emit(const Column& column, std::size_t record, std::uint16_t raw,
                        std::uint8_t reflectivity, std::int32_t time_ns, std::uint8_t flags,
                        PacketPoints& out) const noexcept {
  if (raw == 0 || raw < min_raw_ || raw > max_raw_) {
    ++out.filtered_points;
    return;
  }
  const double d = raw * L::kDistanceUnitM;
  const LaserTerms& laser = lasers_[record % kVlp16Lasers];
  const double advance = column.rate_cdeg * vlp16_offset_in_block_ns(record) /
                         static_cast<double>(kVlp16BlockPeriodNs);
  double sin_delta = 0.0;
  double cos_delta = 1.0;
  small_angle_sincos(advance * kCdegToRad, sin_delta, cos_delta);
  const double cos_a = column.cos_azimuth * cos_delta - column.sin_azimuth * sin_delta;
  const double sin_a = column.sin_azimuth * cos_delta + column.cos_azimuth * sin_delta;
  const double horizontal = d * laser.cos_elevation;
  LidarPoint& p = out.points[out.count++];
  p.x = static_cast<float>(horizontal * cos_a);
  p.y = static_cast<float>(-horizontal * sin_a);
  p.z = static_cast<float>(d * laser.sin_elevation + laser.vertical_offset_m);
  p.range = static_cast<float>(d);
  p.intensity = static_cast<float>(reflectivity);
  p.time_ns = time_ns;
  p.azimuth_cdeg = static_cast<std::uint16_t>(
      static_cast<std::uint32_t>(column.azimuth_cdeg + advance + 0.5) % 36000U);
  p.ring = laser.ring;
  p.return_flags = flags;
}

}  // namespace lins
