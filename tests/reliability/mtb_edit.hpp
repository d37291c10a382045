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

/// Overwrites component `index` of the MTData2 data item of type `xdi_type` (precision and
/// coordinate bits ignored, e.g. 0x4020 Acceleration, 0x8020 RateOfTurn; float32 or float64)
/// in `frame` with `value`, and fixes the frame's checksum: a well-formed frame carrying a
/// value no sensor sends. False when the frame holds no such float item.
bool set_mtdata2_value(std::vector<std::uint8_t>& bytes, const XbusSpan& frame,
                       std::uint16_t xdi_type, std::size_t index, double value);

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& path);
void write_bytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes);

}  // namespace lins::reliability
