#include "lidar_decode.hpp"

#include <cstdio>
#include <memory>
#include <ostream>
#include <stdexcept>

#include "format.hpp"
#include "lidar_packets.hpp"
#include "lins/core/lidar_clock.hpp"
#include "lins/core/scan_assembler.hpp"
#include "lins/io/pcap_source.hpp"
#include "lins/io/udp_source.hpp"

namespace lins::tools {
namespace {

// Rotation rate from the azimuth advance between consecutive data packets (gaps skipped).
class RpmEstimate {
 public:
  void add(std::uint16_t azimuth_cdeg, TimeNs t) {
    if (have_ && t > last_t_ && t - last_t_ < 10 * kNsPerMs) {
      advance_cdeg_ += (azimuth_cdeg + 36000 - last_az_) % 36000;
      elapsed_ += t - last_t_;
    }
    have_ = true;
    last_az_ = azimuth_cdeg;
    last_t_ = t;
  }
  [[nodiscard]] double rpm() const {
    return elapsed_ > 0 ? static_cast<double>(advance_cdeg_) / 36000.0 / to_seconds(elapsed_) * 60.0
                        : 0.0;
  }

 private:
  bool have_ = false;
  std::uint16_t last_az_ = 0;
  TimeNs last_t_ = 0;
  std::uint64_t advance_cdeg_ = 0;
  TimeNs elapsed_ = 0;
};

class PointPrinter {
 public:
  PointPrinter(std::ostream& out, bool csv, bool points, const char* group)
      : out_(out), csv_(csv && points), points_(points) {
    if (csv_) out_ << "x,y,z,intensity,ring,time,azimuth_deg,range,return," << group << "\n";
  }
  void header(const std::string& line) {
    if (!csv_) out_ << "# " << line << "\n";
  }
  void point(const LidarPoint& p, TimeNs abs_time, std::uint64_t group) {
    if (!points_) return;
    char buf[160];
    const char* fmt = csv_ ? "%.4f,%.4f,%.4f,%.0f,%u,%s,%.2f,%.4f,%u,%llu\n"
                           : "%.4f %.4f %.4f %.0f %u %s %.2f %.4f %u %llu\n";
    std::snprintf(buf, sizeof buf, fmt, static_cast<double>(p.x), static_cast<double>(p.y),
                  static_cast<double>(p.z), static_cast<double>(p.intensity), p.ring,
                  format_seconds(abs_time).c_str(), p.azimuth_cdeg / 100.0,
                  static_cast<double>(p.range), p.return_flags,
                  static_cast<unsigned long long>(group));
    out_ << buf;
  }

 private:
  std::ostream& out_;
  bool csv_;
  bool points_;
};

struct Totals {
  std::uint64_t scans = 0;
  std::uint64_t scan_points = 0;
  std::uint64_t partial_scans = 0;
};

void print_scan(PointPrinter& printer, const Scan& scan, bool partial) {
  printer.header(
      "scan " + std::to_string(scan.sequence) + (partial ? " (partial, end of capture)" : "") +
      " start=" + format_seconds(scan.start_time) + " end=" + format_seconds(scan.end_time) +
      " points=" + std::to_string(scan.points.size()) + " packets=" + std::to_string(scan.packets) +
      " missing=" + std::to_string(scan.missing_packets));
  for (const auto& p : scan.points) printer.point(p, scan.start_time + p.time_ns, scan.sequence);
}

// Every UDP port passes: datagrams to neither configured port are counted per port by the
// decoder, so the summary can say where the data went (a wrong model or port is obvious).
io::PcapFilter make_filter(const LidarConfig& lidar, bool filter_source) {
  io::PcapFilter f;
  if (filter_source && !lidar.sensor_address.empty()) {
    const auto ip = io::parse_ipv4(lidar.sensor_address);
    if (!ip)
      throw std::runtime_error("lidar.sensor_address '" + lidar.sensor_address + "' is not IPv4");
    f.src_ip = *ip;
  }
  return f;
}

void print_summary(std::ostream& err, const io::PcapSource& src, const LidarPacketDecoder& dec,
                   const Totals& totals, const ScanAssemblerCounters* asm_counters,
                   const LidarClockStats& clock, double rpm) {
  const auto& c = dec.counts();
  const auto& s = src.stats();
  err << "lins-decode: " << src.name() << "\n"
      << "  packets: " << c.data_packets << " data, " << c.aux_packets << " position/difop, "
      << c.decode_errors << " rejected by the decoder\n"
      << "  points: " << c.points << " (" << c.filtered_points << " returns out of range, "
      << c.bad_blocks << " bad blocks)\n";
  if (asm_counters != nullptr) {
    err << "  scans: " << totals.scans << " complete + " << totals.partial_scans
        << " partial at end (" << totals.scan_points << " points), missing packets "
        << asm_counters->missing_packets << ", dropped scans " << asm_counters->dropped_scans
        << ", late packets " << asm_counters->late_packets << "\n";
  }
  if (!c.other_ports.empty()) {
    err << "  other ports:";
    for (const auto& [port, n] : c.other_ports) err << " " << n << " datagrams to UDP " << port << ";";
    err << " not lidar.port " << dec.ports().first << " / lidar.aux_port " << dec.ports().second
        << " (wrong lidar.model, or give lidar.port / lidar.aux_port)\n";
  }
  err << "  drops: " << s.filtered << " datagrams filtered (port/source/non-UDP), " << s.truncated
      << " truncated, " << s.fragments << " IP fragments, " << s.malformed << " malformed\n"
      << "  model: " << to_string(dec.model()) << " (configured)";
  if (c.product_id) {
    char id[8];
    std::snprintf(id, sizeof id, "0x%02X", *c.product_id);
    err << ", product-id byte " << id;
  }
  char rpm_text[32];
  std::snprintf(rpm_text, sizeof rpm_text, "%.1f", rpm);
  err << "\n  return mode: " << return_mode_name(c.return_mode) << "\n  rpm: " << rpm_text << "\n"
      << "  sensor clock: " << clock.unlocked_packets << " of " << clock.packets
      << " packets unlocked (sensor time mapped onto the capture clock), receive - sensor offset "
      << format_seconds(clock.offset_ns) << " s\n";
}

}  // namespace

int decode_lidar_capture(const std::filesystem::path& capture, const Config& config,
                         const LidarDecodeOptions& options, std::ostream& out, std::ostream& err) {
  io::PcapSource src(capture, make_filter(config.lidar, options.filter_source));
  LidarPacketDecoder decoder(config.lidar);
  LidarClock clock(config.lidar);
  std::unique_ptr<ScanAssembler> assembler;
  if (options.scans) assembler = std::make_unique<ScanAssembler>(config.lidar, decoder.geometry());
  PointPrinter printer(out, options.csv, options.points, options.scans ? "scan" : "packet");
  auto packet = std::make_unique<PacketPoints>();
  RpmEstimate rpm;
  Totals totals;
  io::SourceRecord rec;
  while (src.read(rec, std::chrono::milliseconds(0)) == io::ReadStatus::kOk) {
    if (decoder.decode(rec, *packet) != LidarPacketDecoder::Kind::kData) continue;
    const LidarTime t = clock.resolve(packet->stamp, rec.receive_time);
    rpm.add(packet->first_azimuth_cdeg, t.time);
    if (!assembler) {
      const std::uint64_t n = decoder.counts().data_packets - 1;
      printer.header("packet " + std::to_string(n) + " t=" + format_seconds(t.time) +
                     " points=" + std::to_string(packet->count) +
                     " azimuth=" + std::to_string(packet->first_azimuth_cdeg / 100.0) + ".." +
                     std::to_string(packet->last_azimuth_cdeg / 100.0));
      for (std::size_t i = 0; i < packet->count; ++i) {
        printer.point(packet->points[i], t.time + packet->points[i].time_ns, n);
      }
      continue;
    }
    for (auto scan = assembler->process(*packet, t.time); scan; scan = assembler->poll()) {
      print_scan(printer, *scan, false);
      ++totals.scans;
      totals.scan_points += scan->points.size();
      assembler->release(scan->pool_index);
    }
  }
  if (assembler) {
    for (auto scan = assembler->flush(); scan; scan = assembler->poll()) {
      print_scan(printer, *scan, true);
      ++totals.partial_scans;
      totals.scan_points += scan->points.size();
      assembler->release(scan->pool_index);
    }
  }
  out.flush();
  print_summary(err, src, decoder, totals, assembler ? &assembler->counters() : nullptr,
                clock.stats(), rpm.rpm());
  return decoder.counts().data_packets > 0 ? 0 : 1;
}

}  // namespace lins::tools
