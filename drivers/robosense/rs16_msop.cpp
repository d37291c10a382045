#include "drivers/robosense/rs16_msop.hpp"

#include <algorithm>
#include <cmath>

#include "drivers/robosense/rs16_layout.hpp"
#include "drivers/robosense/rs16_time.hpp"

namespace lins {

namespace {

inline constexpr double kCdegToRad = 3.14159265358979323846 / 18000.0;
inline constexpr std::int32_t kFullTurnCdeg = 36000;

template <std::size_t N>
[[nodiscard]] bool matches(ByteSpan buf, std::size_t offset,
                           const std::array<std::uint8_t, N>& bytes) noexcept {
  return std::equal(bytes.begin(), bytes.end(), buf.begin() + static_cast<std::ptrdiff_t>(offset));
}

[[nodiscard]] constexpr std::size_t block_offset(std::size_t b) noexcept {
  return rs16::kMsopFirstBlock + b * rs16::kMsopBlockBytes;
}

/// Per-packet constants shared by every block.
struct PacketContext {
  const Rs16Calibration& cal;
  const Rs16DecodeOptions& opt;
  bool dual;
  std::int32_t block_ns;      ///< duration of one block
  double nominal_step_cdeg;   ///< azimuth swept in one block at the calibration's rpm
  std::uint8_t single_flags;  ///< return flag of single-return points
};

struct BlockScan {
  std::array<bool, rs16::kBlocks> valid{};
  std::array<std::int32_t, rs16::kBlocks> azimuth{};
};

[[nodiscard]] BlockScan scan_blocks(ByteSpan p) noexcept {
  BlockScan s;
  for (std::size_t b = 0; b < rs16::kBlocks; ++b) {
    const std::size_t base = block_offset(b);
    const auto az = load_be<std::uint16_t>(p, base + rs16::kBlockAzimuth);
    s.azimuth[b] = az;
    s.valid[b] = p[base + rs16::kBlockFlag] == rs16::kBlockFlag0 &&
                 p[base + rs16::kBlockFlag + 1] == rs16::kBlockFlag1 && az < kFullTurnCdeg;
  }
  return s;
}

/// Azimuth swept from block b to the next: (A_{b+1} - A_b) mod 360 deg, or the nominal step
/// for the last block, a bad next block, or a gap wider than the FOV threshold (§2.7).
[[nodiscard]] double block_step_cdeg(const BlockScan& s, std::size_t b,
                                     const PacketContext& ctx) noexcept {
  if (b + 1 >= rs16::kBlocks || !s.valid[b + 1]) {
    return ctx.nominal_step_cdeg;
  }
  const std::int32_t d = (s.azimuth[b + 1] - s.azimuth[b] + kFullTurnCdeg) % kFullTurnCdeg;
  return d > ctx.opt.fov_gap_cdeg ? ctx.nominal_step_cdeg : static_cast<double>(d);
}

struct Firing {
  std::size_t channel;
  std::int32_t time_ns;  ///< from the packet stamp
  double azimuth_cdeg;   ///< interpolated, [0, 36000)
};

/// Appends one return (or counts it as filtered). x/y/z per §2.9 with the Rx lens offset.
void emit(PacketPoints& out, const PacketContext& ctx, const Firing& f, std::uint16_t raw,
          std::uint8_t reflectivity, std::uint8_t flags) noexcept {
  const double d = static_cast<double>(raw) * ctx.cal.distance_resolution_m();
  if (raw == 0 || d < ctx.opt.min_range_m || d > ctx.opt.max_range_m) {
    ++out.filtered_points;
    return;
  }
  const double a = f.azimuth_cdeg * kCdegToRad;
  const double ca = std::cos(a);
  const double sa = std::sin(a);
  const double horizontal = d * ctx.cal.cos_vertical(f.channel);
  LidarPoint& pt = out.points[out.count++];
  pt.x = static_cast<float>(horizontal * ca + rs16::kLensOffsetRx * ca);
  pt.y = static_cast<float>(-horizontal * sa - rs16::kLensOffsetRx * sa);
  pt.z = static_cast<float>(d * ctx.cal.sin_vertical(f.channel) + rs16::kLensOffsetRz);
  pt.range = static_cast<float>(d);
  pt.intensity = static_cast<float>(reflectivity);
  pt.time_ns = f.time_ns;
  const auto az = static_cast<std::int32_t>(std::lround(f.azimuth_cdeg));
  pt.azimuth_cdeg = static_cast<std::uint16_t>(az >= kFullTurnCdeg ? az - kFullTurnCdeg : az);
  pt.ring = ctx.cal.ring(f.channel);
  pt.return_flags = flags;
}

[[nodiscard]] Firing firing_at(const PacketContext& ctx, std::size_t b, std::size_t record,
                               double azimuth0, double step) noexcept {
  const std::int32_t in_block = rs16_offset_in_block_ns(record, ctx.dual, ctx.opt.timing);
  double az = azimuth0 + step * static_cast<double>(in_block) / static_cast<double>(ctx.block_ns);
  if (az >= kFullTurnCdeg) {
    az -= kFullTurnCdeg;
  }
  return {rs16_channel_of_record(record), static_cast<std::int32_t>(b) * ctx.block_ns + in_block,
          az};
}

void decode_block(ByteSpan p, const BlockScan& s, std::size_t b, const PacketContext& ctx,
                  PacketPoints& out) noexcept {
  const std::size_t records = block_offset(b) + rs16::kBlockRecords;
  const double az0 = s.azimuth[b];
  const double step = block_step_cdeg(s, b, ctx);
  auto raw = [&](std::size_t r) { return load_be<std::uint16_t>(p, records + r * 3); };
  auto refl = [&](std::size_t r) { return p[records + r * 3 + 2]; };
  if (!ctx.dual) {
    for (std::size_t r = 0; r < rs16::kRecordsPerBlock; ++r) {
      emit(out, ctx, firing_at(ctx, b, r, az0, step), raw(r), refl(r), ctx.single_flags);
    }
    return;
  }
  // Dual: records 0..15 first return, 16..31 second return of the same firings (§2.7).
  // First = strongest, second = last [U: inferred from two drivers]; equal returns emitted once.
  for (std::size_t r = 0; r < rs16::kChannels; ++r) {
    const Firing f = firing_at(ctx, b, r, az0, step);
    const std::size_t r2 = r + rs16::kChannels;
    if (raw(r) == raw(r2) && refl(r) == refl(r2)) {
      emit(out, ctx, f, raw(r), refl(r), kReturnStrongest | kReturnLast);
    } else {
      emit(out, ctx, f, raw(r), refl(r), kReturnStrongest);
      emit(out, ctx, f, raw(r2), refl(r2), kReturnLast);
    }
  }
}

[[nodiscard]] Expected<TimeNs, Rs16Error> check_header(ByteSpan p) noexcept {
  if (p.size() != rs16::kPacketBytes) {
    return Unexpected{Rs16Error::kWrongSize};
  }
  if (!matches(p, 0, rs16::kMsopMagic)) {
    return Unexpected{matches(p, 0, rs16::kHelios16pMagic) ? Rs16Error::kHelios16pPacket
                                                           : Rs16Error::kWrongMagic};
  }
  return rs16_calendar_to_utc_ns(read_rs16_calendar(p, rs16::kMsopTimestamp));
}

void reset_output(PacketPoints& out, const Rs16Calibration& cal, const Rs16DecodeOptions& opt,
                  TimeNs stamp) noexcept {
  out.model = LidarModel::kRs16;
  out.return_mode = cal.return_mode();
  // us_past_hour is filled too (exact, from the same stamp) for consumers keyed on it.
  const TimeNs in_hour = ((stamp % kNsPerHour) + kNsPerHour) % kNsPerHour;
  out.stamp =
      LidarStamp{LidarStamp::Kind::kUtcNs, static_cast<std::uint32_t>(in_hour / kNsPerUs), stamp};
  out.first_azimuth_cdeg = 0;
  out.last_azimuth_cdeg = 0;
  out.count = 0;
  out.bad_blocks = 0;
  out.filtered_points = 0;
  out.duration_ns =
      static_cast<std::uint32_t>(rs16_packet_duration_ns(cal.dual_return(), opt.timing));
}

}  // namespace

Expected<Rs16MsopResult, Rs16Error> decode_rs16_msop(ByteSpan p, const Rs16Calibration& cal,
                                                     const Rs16DecodeOptions& opt,
                                                     PacketPoints& out) noexcept {
  const auto stamp = check_header(p);
  if (!stamp) {
    out.count = 0;
    return Unexpected{stamp.error()};
  }
  reset_output(out, cal, opt, stamp.value());
  const bool dual = cal.dual_return();
  const std::int32_t block_ns = rs16_block_duration_ns(dual, opt.timing);
  // cdeg per block = rpm / 60 * 36000 cdeg/s * block duration.
  const double nominal_step = cal.rpm() * 600.0 * static_cast<double>(block_ns) * 1e-9;
  const std::uint8_t single_flags =
      cal.return_mode() == ReturnMode::kLast ? kReturnLast : kReturnStrongest;
  const PacketContext ctx{cal, opt, dual, block_ns, nominal_step, single_flags};

  const BlockScan blocks = scan_blocks(p);
  bool any_valid = false;
  for (std::size_t b = 0; b < rs16::kBlocks; ++b) {
    if (!blocks.valid[b]) {
      ++out.bad_blocks;
      continue;
    }
    const auto az = static_cast<std::uint16_t>(blocks.azimuth[b]);
    out.first_azimuth_cdeg = any_valid ? out.first_azimuth_cdeg : az;
    out.last_azimuth_cdeg = az;
    any_valid = true;
    decode_block(p, blocks, b, ctx, out);
  }
  if (!any_valid) {
    return Unexpected{Rs16Error::kNoValidBlocks};
  }
  Rs16MsopResult result;
  result.temperature_c =
      decode_rs16_temperature(p[rs16::kMsopTemperature], p[rs16::kMsopTemperature + 1]);
  result.calibration_source = cal.source();
  result.calibration_from_difop = cal.source() == Rs16CalibrationSource::kDifop;
  result.difop_seen = cal.difop_seen();
  result.tail_ok = matches(p, rs16::kMsopTail, rs16::kMsopTailBytes);
  return result;
}

}  // namespace lins
