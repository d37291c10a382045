#include "lins/pipeline/crc.hpp"

#include <array>

namespace lins::pipeline {
namespace {

constexpr std::uint32_t kCrc32cPoly = 0x82F63B78U;  // Castagnoli, bit-reflected

constexpr std::array<std::uint32_t, 256> make_crc32c_table() noexcept {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1U) != 0 ? (c >> 1U) ^ kCrc32cPoly : c >> 1U;
    table[i] = c;
  }
  return table;
}

constexpr auto kCrc32cTable = make_crc32c_table();

}  // namespace

std::uint32_t crc32c(std::span<const std::uint8_t> data) noexcept {
  std::uint32_t c = 0xFFFFFFFFU;
  for (const std::uint8_t b : data) c = kCrc32cTable[(c ^ b) & 0xFFU] ^ (c >> 8U);
  return c ^ 0xFFFFFFFFU;
}

}  // namespace lins::pipeline
