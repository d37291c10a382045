// Splitting and rewriting raw Xbus logs (.mtb) for serial-stream faults: garbage between
// frames, a bad checksum every N frames, a log without MTData2.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace lins::reliability {

struct XbusSpan {
  std::size_t offset = 0;  ///< of the 0xFA preamble
  std::size_t size = 0;    ///< whole frame, preamble to checksum
  std::uint8_t mid = 0;
};

/// Frames of a clean Xbus byte stream (stops at the first byte that does not start a frame).
std::vector<XbusSpan> split_xbus(const std::vector<std::uint8_t>& bytes);

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& path);
void write_bytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes);

}  // namespace lins::reliability
