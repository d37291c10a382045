#include "tests/reliability/mtb_edit.hpp"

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
