#include "recorder.hpp"

#include <chrono>
#include <memory>
#include <mutex>
#include <ostream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "lins/frontend/lidar_driver.hpp"
#include "lins/io/log.hpp"
#include "lins/io/pcap_writer.hpp"
#include "lins/io/serial_source.hpp"
#include "lins/io/udp_source.hpp"
#include "lins/io/xlog.hpp"

namespace lins::tools {
namespace {

using namespace std::chrono_literals;
constexpr auto kPollTimeout = 200ms;  // how quickly a thread notices the stop flag
constexpr auto kFlushEvery = 1s;

io::UdpSourceOptions udp_options(const LidarConfig& lidar, std::uint16_t port) {
  io::UdpSourceOptions o;
  o.bind_address = lidar.bind_address;
  o.port = port;
  o.receive_buffer_bytes = lidar.receive_buffer_bytes;
  o.max_datagram_bytes = 1500;
  if (!lidar.sensor_address.empty()) {
    o.accept_src_ip = io::parse_ipv4(lidar.sensor_address);
    if (!o.accept_src_ip) {
      throw std::runtime_error("lidar.sensor_address '" + lidar.sensor_address + "' is not IPv4");
    }
  }
  return o;
}

// Shared pcap writer: both UDP threads append whole records under the mutex.
struct PcapSink {
  io::PcapWriter writer;
  std::mutex mutex;
  explicit PcapSink(const std::filesystem::path& p) : writer(p) {}
};

// What the recorded datagrams decode as with the configured lidar.model (the daemon's driver and
// port rule): a recording made with the wrong model or ports is obvious in the summary, not
// only when it is replayed. One per receive thread (each with its own driver and buffer).
struct LidarCensus {
  explicit LidarCensus(const LidarConfig& c) : config(c), driver(make_lidar_driver(c)) {}
  void add(const io::SourceRecord& rec) {
    switch (decode_lidar_datagram(*driver, config, rec, *points)) {
      case LidarDatagram::kData:
        ++data;
        break;
      case LidarDatagram::kAux:
        ++aux;
        break;
      case LidarDatagram::kBadData:
      case LidarDatagram::kBadAux:
        ++rejected;
        break;
      case LidarDatagram::kOtherPort:
        break;
    }
  }
  LidarConfig config;
  std::unique_ptr<LidarDriver> driver;
  std::unique_ptr<PacketPoints> points = std::make_unique<PacketPoints>();
  std::uint64_t data = 0;
  std::uint64_t aux = 0;
  std::uint64_t rejected = 0;
};

bool expired(std::chrono::steady_clock::time_point end) {
  return end != std::chrono::steady_clock::time_point{} && std::chrono::steady_clock::now() >= end;
}

void udp_loop(io::UdpSource& src, PcapSink& sink, LidarCensus& census,
              const std::atomic<bool>& stop, std::chrono::steady_clock::time_point end) {
  io::SourceRecord rec;
  auto next_flush = std::chrono::steady_clock::now() + kFlushEvery;
  while (!stop.load(std::memory_order_relaxed) && !expired(end)) {
    const auto st = src.read(rec, kPollTimeout);
    if (st == io::ReadStatus::kOk) {
      const std::lock_guard lock(sink.mutex);
      sink.writer.write_udp(rec.receive_time, rec.src_ip, rec.src_port, rec.dst_ip, rec.dst_port,
                            rec.data);
      census.add(rec);
    }
    if (std::chrono::steady_clock::now() >= next_flush) {
      const std::lock_guard lock(sink.mutex);
      sink.writer.flush();  // a killed recorder loses at most ~1 s
      next_flush += kFlushEvery;
    }
  }
}

void serial_loop(io::SerialSource& src, io::XlogWriter& writer, const std::atomic<bool>& stop,
                 std::chrono::steady_clock::time_point end) {
  io::SourceRecord rec;
  auto next_flush = std::chrono::steady_clock::now() + kFlushEvery;
  while (!stop.load(std::memory_order_relaxed) && !expired(end)) {
    if (src.read(rec, kPollTimeout) == io::ReadStatus::kOk)
      writer.write(rec.receive_time, rec.data);
    if (std::chrono::steady_clock::now() >= next_flush) {
      writer.flush();
      next_flush += kFlushEvery;
    }
  }
}

void print_source(std::ostream& err, const io::Source& s) {
  const auto& st = s.stats();
  err << "  " << s.name() << ": " << st.records << " records, " << st.bytes << " bytes, "
      << st.filtered << " from other senders, " << st.oversize << " oversize, " << st.errors
      << " errors";
  if (st.disconnects > 0)
    err << ", " << st.disconnects << " disconnects, " << st.reconnects << " reconnects";
  err << "\n";
}

}  // namespace

int record(const Config& config, const RecordOptions& options, const std::atomic<bool>& stop,
           std::ostream& err) {
  std::vector<std::unique_ptr<io::UdpSource>> udp;
  std::vector<std::unique_ptr<LidarCensus>> census;
  std::unique_ptr<PcapSink> pcap;
  if (options.pcap) {
    udp.push_back(std::make_unique<io::UdpSource>(udp_options(config.lidar, config.lidar.port)));
    if (config.lidar.aux_port != config.lidar.port) {
      udp.push_back(
          std::make_unique<io::UdpSource>(udp_options(config.lidar, config.lidar.aux_port)));
    }
    for (std::size_t i = 0; i < udp.size(); ++i)
      census.push_back(std::make_unique<LidarCensus>(config.lidar));
    pcap = std::make_unique<PcapSink>(*options.pcap);
  }
  std::unique_ptr<io::SerialSource> serial;
  std::unique_ptr<io::XlogWriter> xlog;
  if (options.xlog) {
    io::SerialSourceOptions so;
    so.device = config.imu.device;
    so.baud = config.imu.baud;
    serial = std::make_unique<io::SerialSource>(so);
    xlog = std::make_unique<io::XlogWriter>(*options.xlog);
  }
  const auto start = std::chrono::steady_clock::now();
  const auto end = options.max_seconds > 0
                       ? start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                     std::chrono::duration<double>(options.max_seconds))
                       : std::chrono::steady_clock::time_point{};
  io::io_logger().info("recording{}{}; stop with Ctrl-C",
                       options.pcap ? " lidar to " + options.pcap->string() : "",
                       options.xlog ? " imu to " + options.xlog->string() : "");
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < udp.size(); ++i) {
    threads.emplace_back(udp_loop, std::ref(*udp[i]), std::ref(*pcap), std::ref(*census[i]),
                         std::cref(stop), end);
  }
  if (serial)
    threads.emplace_back(serial_loop, std::ref(*serial), std::ref(*xlog), std::cref(stop), end);
  for (auto& t : threads) t.join();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (pcap) pcap->writer.flush();
  if (xlog) xlog->flush();

  err << "lins-record: " << seconds << " s\n";
  for (const auto& u : udp) print_source(err, *u);
  if (pcap) {
    err << "  pcap " << options.pcap->string() << ": " << pcap->writer.records() << " records, "
        << pcap->writer.write_errors() << " write errors\n";
    std::uint64_t data = 0, aux = 0, rejected = 0;
    for (const auto& c : census) {
      data += c->data;
      aux += c->aux;
      rejected += c->rejected;
    }
    err << "  as " << to_string(config.lidar.model) << ": " << data << " data packets, " << aux
        << " position/DIFOP, " << rejected << " rejected by the decoder"
        << (rejected > 0 && data == 0 ? " (wrong lidar.model?)" : "") << "\n";
  }
  if (serial) print_source(err, *serial);
  if (xlog) {
    err << "  xlog " << options.xlog->string() << ": " << xlog->records() << " records, "
        << xlog->write_errors() << " write errors\n";
  }
  const bool write_failed =
      (pcap && pcap->writer.write_errors() > 0) || (xlog && xlog->write_errors() > 0);
  return write_failed ? 1 : 0;
}

}  // namespace lins::tools
