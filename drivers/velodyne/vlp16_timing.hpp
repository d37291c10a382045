// VLP-16 / Puck Hi-Res firing timing (wire-formats.md §1.6): the offset of every data record's
// firing from the packet timestamp (the first firing of block 0), for single and dual return.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace lins {

inline constexpr std::int32_t kVlp16FiringIntervalNs = 2'304;   ///< one laser firing, 2.304 us
inline constexpr std::int32_t kVlp16SequencePeriodNs = 55'296;  ///< 16 firings + 18.432 us recharge
inline constexpr std::int32_t kVlp16BlockPeriodNs = 2 * kVlp16SequencePeriodNs;  ///< 110.592 us
inline constexpr std::uint32_t kVlp16SinglePacketPeriodNs =
    12U * kVlp16BlockPeriodNs;                                                       // 1327.104 us
inline constexpr std::uint32_t kVlp16DualPacketPeriodNs = 6U * kVlp16BlockPeriodNs;  // 663.552 us
inline constexpr std::size_t kVlp16Blocks = 12;
inline constexpr std::size_t kVlp16RecordsPerBlock = 32;
inline constexpr std::size_t kVlp16Lasers = 16;

/// Firing-sequence index of record `record` of block `block`: single return s = 2b + floor(r/16);
/// dual return s = 2 floor(b/2) + floor(r/16) (blocks 2k and 2k+1 hold the same firings).
[[nodiscard]] constexpr std::int32_t vlp16_sequence_index(std::size_t block, std::size_t record,
                                                          bool dual) noexcept {
  const std::size_t column = dual ? block / 2 : block;  // firing pair the block belongs to
  return static_cast<std::int32_t>(2 * column + record / kVlp16Lasers);
}

/// Offset of a record's firing within its block's firing pair (0 .. 105.984 us):
/// 2.304 us (r mod 16) + 55.296 us floor(r/16).
[[nodiscard]] constexpr std::int32_t vlp16_offset_in_block_ns(std::size_t record) noexcept {
  return static_cast<std::int32_t>(record % kVlp16Lasers) * kVlp16FiringIntervalNs +
         static_cast<std::int32_t>(record / kVlp16Lasers) * kVlp16SequencePeriodNs;
}

/// TimeOffset = 55.296 us * s + 2.304 us * (r mod 16), in nanoseconds (exact integers).
[[nodiscard]] constexpr std::int32_t vlp16_firing_offset_ns(std::size_t block, std::size_t record,
                                                            bool dual) noexcept {
  return vlp16_sequence_index(block, record, dual) * kVlp16SequencePeriodNs +
         static_cast<std::int32_t>(record % kVlp16Lasers) * kVlp16FiringIntervalNs;
}

/// The whole table, [dual][block][record], built at compile time.
struct Vlp16TimingTable {
  std::array<std::array<std::array<std::int32_t, kVlp16RecordsPerBlock>, kVlp16Blocks>, 2> ns{};

  constexpr Vlp16TimingTable() noexcept {
    for (std::size_t d = 0; d < 2; ++d) {
      for (std::size_t b = 0; b < kVlp16Blocks; ++b) {
        for (std::size_t r = 0; r < kVlp16RecordsPerBlock; ++r) {
          ns[d][b][r] = vlp16_firing_offset_ns(b, r, d == 1);
        }
      }
    }
  }
  [[nodiscard]] constexpr std::int32_t offset_ns(std::size_t block, std::size_t record,
                                                 bool dual) const noexcept {
    return ns[dual ? 1 : 0][block][record];
  }
};

inline constexpr Vlp16TimingTable kVlp16Timing{};

static_assert(vlp16_firing_offset_ns(0, 15, false) == 34'560);
static_assert(vlp16_firing_offset_ns(0, 16, false) == 55'296);
static_assert(vlp16_firing_offset_ns(5, 20, false) == 617'472);
static_assert(vlp16_firing_offset_ns(11, 31, false) == 1'306'368);
static_assert(vlp16_firing_offset_ns(5, 20, true) == 285'696);
static_assert(vlp16_firing_offset_ns(11, 31, true) == 642'816);

}  // namespace lins
