#include "tests/reliability/mtb_edit.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace lins::reliability {

std::vector<XbusSpan> split_xbus(const std::vector<std::uint8_t>& b) {
  std::vector<XbusSpan> frames;
  std::size_t i = 0;
  // PRE(0xFA) BID MID LEN [EXTLEN hi lo when LEN = 0xFF] DATA CS
  while (i + 5 <= b.size() && b[i] == 0xFA) {
    std::size_t len = b[i + 3];
    std::size_t header = 4;
    if (len == 0xFF) {
      if (i + 7 > b.size()) break;
      len = (static_cast<std::size_t>(b[i + 4]) << 8) | b[i + 5];
      header = 6;
    }
    const std::size_t size = header + len + 1;
    if (i + size > b.size()) break;
    frames.push_back(XbusSpan{i, size, b[i + 2]});
    i += size;
  }
  return frames;
}

namespace {

void store_be(std::uint8_t* out, std::uint64_t bits, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) {
    out[i] = static_cast<std::uint8_t>(bits >> (8 * (size - 1 - i)));
  }
}

/// Writes `value` as big-endian float32 (precision bits 0) or float64 (3); false otherwise.
bool store_float(std::uint8_t* out, std::uint16_t xdi, double value) {
  if ((xdi & 0x3U) == 0) {
    const auto f = static_cast<float>(value);  // 3e38 still fits; NaN / inf stay themselves
    std::uint32_t bits = 0;
    std::memcpy(&bits, &f, sizeof bits);
    store_be(out, bits, 4);
    return true;
  }
  if ((xdi & 0x3U) == 3) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    store_be(out, bits, 8);
    return true;
  }
  return false;  // fixed-point precisions cannot carry NaN / inf
}

}  // namespace

bool set_mtdata2_value(std::vector<std::uint8_t>& b, const XbusSpan& frame, std::uint16_t type,
                       std::size_t index, double value) {
  const std::size_t header = b[frame.offset + 3] == 0xFF ? 6 : 4;
  const std::size_t begin = frame.offset + header;
  const std::size_t end = frame.offset + frame.size - 1;  // the checksum byte
  bool changed = false;
  for (std::size_t i = begin; i + 3 <= end;) {  // XDI (2, BE) size (1) data
    const auto xdi = static_cast<std::uint16_t>((b[i] << 8) | b[i + 1]);
    const std::size_t size = b[i + 2];
    const std::size_t width = (xdi & 0x3U) == 3 ? 8 : 4;
    if ((xdi & 0xFFF0U) == type && (index + 1) * width <= size) {
      changed = store_float(&b[i + 3 + index * width], xdi, value) || changed;
    }
    i += 3 + size;
  }
  if (!changed) return false;
  unsigned sum = 0;  // BID .. last data byte + checksum = 0 mod 256
  for (std::size_t i = frame.offset + 1; i < end; ++i) sum += b[i];
  b[end] = static_cast<std::uint8_t>(0x100U - (sum & 0xFFU));
  return true;
}

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace lins::reliability
