// Writes a run to DIR: lidar.pcap (Ethernet/IPv4/UDP, receive times as record stamps),
// imu.mtb (the raw Xbus byte stream), imu.xlog (the same frames with receive times) and
// groundtruth.tum (IMU body pose at IMU rate, world = gravity-aligned, origin at the first pose).
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>

#include "lins/io/pcap_writer.hpp"
#include "lins/io/xlog.hpp"
#include "tools/lins-sim/simulator.hpp"

namespace lins::sim {

class FileSink final : public SimSink {
 public:
  /// Creates the directory and the files; throws std::runtime_error naming a file on failure.
  explicit FileSink(const std::filesystem::path& dir);
  ~FileSink() override;
  FileSink(const FileSink&) = delete;
  FileSink& operator=(const FileSink&) = delete;

  void on_datagram(const Datagram& d) override;
  void on_imu(const ImuFrame& frame) override;
  /// Flushes and closes everything; throws when a write failed.
  void close();

 private:
  std::filesystem::path dir_;
  std::unique_ptr<io::PcapWriter> pcap_;
  std::unique_ptr<io::XlogWriter> xlog_;
  std::FILE* mtb_ = nullptr;
  std::FILE* gt_ = nullptr;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  bool have_origin_ = false;
  bool write_failed_ = false;
};

}  // namespace lins::sim
