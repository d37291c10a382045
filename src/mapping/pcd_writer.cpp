#include "lins/mapping/pcd_writer.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace lins::mapping {

std::uint64_t write_pcd(const std::filesystem::path& path, const VoxelMap& map) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    throw std::runtime_error("cannot write map " + path.string() + ": " + std::strerror(errno));
  }
  const std::uint64_t n = map.point_count();
  const std::string header =
      "# .PCD v0.7 - Point Cloud Data file format (linsd map)\n"
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
      "WIDTH " +
      std::to_string(n) +
      "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
      "POINTS " +
      std::to_string(n) + "\nDATA binary\n";
  bool ok = std::fwrite(header.data(), 1, header.size(), f) == header.size();
  std::uint64_t written = 0;
  map.for_each_point([&](const Eigen::Vector3f& p) {
    const float xyz[3] = {p.x(), p.y(), p.z()};
    ok = ok && std::fwrite(xyz, sizeof(float), 3, f) == 3;
    ++written;
  });
  // Every byte on disk before success is reported (a full disk shows at fflush / fsync).
  int err = ok ? 0 : (errno != 0 ? errno : EIO);
  if (err == 0 && std::fflush(f) != 0) err = errno;
  if (err == 0 && ::fsync(::fileno(f)) != 0) err = errno;
  if (std::fclose(f) != 0 && err == 0) err = errno;
  if (err != 0 || written != n) {
    throw std::runtime_error("failed writing map " + path.string() + ": " +
                             (err != 0 ? std::strerror(err) : "point count changed"));
  }
  return written;
}

}  // namespace lins::mapping
