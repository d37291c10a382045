#include "tools/lins-sim/file_sink.hpp"

#include <Eigen/Geometry>
#include <stdexcept>

#include "lins/trajectory/tum.hpp"

namespace lins::sim {
namespace {

std::FILE* open_or_throw(const std::filesystem::path& p) {
  std::FILE* f = std::fopen(p.c_str(), "wb");
  if (f == nullptr) throw std::runtime_error("cannot create '" + p.string() + "'");
  return f;
}

}  // namespace

FileSink::FileSink(const std::filesystem::path& dir) : dir_(dir) {
  std::filesystem::create_directories(dir);
  pcap_ = std::make_unique<io::PcapWriter>(dir / "lidar.pcap");
  xlog_ = std::make_unique<io::XlogWriter>(dir / "imu.xlog");
  mtb_ = open_or_throw(dir / "imu.mtb");
  gt_ = open_or_throw(dir / "groundtruth.tum");
  std::fprintf(gt_, "# lins-sim ground truth: time x y z qx qy qz qw (IMU body in world)\n");
}

FileSink::~FileSink() {
  if (mtb_ != nullptr) std::fclose(mtb_);
  if (gt_ != nullptr) std::fclose(gt_);
}

void FileSink::on_datagram(const Datagram& d) {
  if (!pcap_->write_udp(d.receive_time, d.src_ip, d.src_port, d.dst_ip, d.dst_port,
                        ByteSpan(d.bytes.data(), d.size))) {
    write_failed_ = true;
  }
}

void FileSink::on_imu(const ImuFrame& f) {
  if (!have_origin_) {
    origin_ = f.truth.p;
    have_origin_ = true;
  }
  const Eigen::Vector3d p = f.truth.p - origin_;
  const Eigen::Quaterniond q(f.truth.R);
  trajectory::LineBuffer line;
  const std::size_t n = trajectory::format_tum_line(f.sample_time, p, q, line);
  if (std::fwrite(line.data(), 1, n, gt_) != n) write_failed_ = true;
  if (f.dropped) return;
  if (std::fwrite(f.bytes.data(), 1, f.size, mtb_) != f.size) write_failed_ = true;
  if (!xlog_->write(f.receive_time, ByteSpan(f.bytes.data(), f.size))) write_failed_ = true;
}

void FileSink::close() {
  pcap_->flush();
  xlog_->flush();
  const bool mtb_bad = std::fclose(mtb_) != 0;
  const bool gt_bad = std::fclose(gt_) != 0;
  mtb_ = nullptr;
  gt_ = nullptr;
  pcap_.reset();
  xlog_.reset();
  if (write_failed_ || mtb_bad || gt_bad) {
    throw std::runtime_error("writing the outputs in '" + dir_.string() + "' failed");
  }
}

}  // namespace lins::sim
