// RS-LiDAR-16 firing times (wire-formats.md §2.6): which firing sequence a record belongs to and
// its time offset from the packet stamp. Header-only so the simulator can place points exactly.
#pragma once

#include <cstddef>
#include <cstdint>

#include "drivers/robosense/rs16_layout.hpp"

namespace lins {

/// Firmware-dependent timing (§2.6, §5 item 8).
enum class Rs16Timing : std::uint8_t {
  kStandard,  ///< 55.5 us per sequence, 2.8 us between firings (manual Appendix A, default)
  kLegacy,    ///< 50 us per sequence, 3 us between firings (older "0.18 deg" firmware)
};

struct Rs16TimingConstants {
  std::int32_t sequence_ns;
  std::int32_t firing_ns;
};

[[nodiscard]] constexpr Rs16TimingConstants rs16_timing_constants(Rs16Timing t) noexcept {
  return t == Rs16Timing::kLegacy ? Rs16TimingConstants{50'000, 3'000}
                                  : Rs16TimingConstants{55'500, 2'800};
}

/// Firing sequences held by one 100-byte block: 2 in single-return mode, 1 in dual (§2.7).
[[nodiscard]] constexpr std::size_t rs16_sequences_per_block(bool dual) noexcept {
  return dual ? 1 : 2;
}

/// Channel (packet order, 0..15) fired by record r of a block.
[[nodiscard]] constexpr std::size_t rs16_channel_of_record(std::size_t record) noexcept {
  return record % rs16::kChannels;
}

/// Time of record `record` in block `block`, ns after the packet stamp (§2.6):
/// single: sequence = 2 b + floor(r / 16); dual: sequence = b; plus (r mod 16) firings.
[[nodiscard]] constexpr std::int32_t rs16_firing_offset_ns(std::size_t block, std::size_t record,
                                                           bool dual, Rs16Timing t) noexcept {
  const auto c = rs16_timing_constants(t);
  const std::size_t sequence = dual ? block : 2 * block + record / rs16::kChannels;
  return static_cast<std::int32_t>(sequence) * c.sequence_ns +
         static_cast<std::int32_t>(record % rs16::kChannels) * c.firing_ns;
}

/// Offset of a record inside its own block (0 for the block's first firing).
[[nodiscard]] constexpr std::int32_t rs16_offset_in_block_ns(std::size_t record, bool dual,
                                                             Rs16Timing t) noexcept {
  return rs16_firing_offset_ns(0, record, dual, t);
}

/// Duration of one block (all its sequences), ns.
[[nodiscard]] constexpr std::int32_t rs16_block_duration_ns(bool dual, Rs16Timing t) noexcept {
  return static_cast<std::int32_t>(rs16_sequences_per_block(dual)) *
         rs16_timing_constants(t).sequence_ns;
}

/// Duration of one packet (12 blocks), ns: 1332 us single / 666 us dual at the standard timing.
[[nodiscard]] constexpr std::int32_t rs16_packet_duration_ns(bool dual, Rs16Timing t) noexcept {
  return static_cast<std::int32_t>(rs16::kBlocks) * rs16_block_duration_ns(dual, t);
}

static_assert(rs16_firing_offset_ns(0, 15, false, Rs16Timing::kStandard) == 42'000);
static_assert(rs16_firing_offset_ns(0, 16, false, Rs16Timing::kStandard) == 55'500);
static_assert(rs16_firing_offset_ns(11, 31, false, Rs16Timing::kStandard) ==
              23 * 55'500 + 15 * 2'800);
static_assert(rs16_firing_offset_ns(3, 20, true, Rs16Timing::kStandard) == 3 * 55'500 + 4 * 2'800);

}  // namespace lins
