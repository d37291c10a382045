// lins-listen: subscribes to the linsd pose stream (linsd protocol or MAVLink ODOMETRY), prints
// or writes TUM, and reports sequence gaps and latency (receive time - message timestamp)
// periodically and at the end (also as JSON with --report FILE).
#include <arpa/inet.h>
#include <net/if.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <boost/program_options.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <string>

#include "lins/pipeline/mavlink_odometry.hpp"
#include "lins/pipeline/pose_message.hpp"
#include "lins/pipeline/udp_endpoint.hpp"
#include "lins/trajectory/tum.hpp"
#include "listen_stats.hpp"

namespace po = boost::program_options;
using namespace lins;
using namespace lins::pipeline;

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int /*sig*/) {
  g_stop = 1;
}

TimeNs realtime_now() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<TimeNs>(ts.tv_sec) * kNsPerSec + ts.tv_nsec;
}

struct Options {
  std::string listen = "0.0.0.0:9870";
  std::string format = "auto";
  std::string tum;
  std::string report;
  bool quiet = false;
  std::uint64_t count = 0;
  double duration = 0.0;
  double stats_interval = 5.0;
};

/// Binds the port; joins the group when the address is multicast. Throws on failure.
int open_socket(const UdpEndpoint& ep) {
  const int fd = ::socket(ep.family, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  const int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(fd, ep.sockaddr_ptr(), ep.length) != 0) {
    throw std::runtime_error("cannot bind " + ep.text + ": " + std::strerror(errno));
  }
  if (!ep.multicast) return fd;
  int rc = 0;
  if (ep.family == AF_INET) {
    ip_mreq m{};
    m.imr_multiaddr = reinterpret_cast<const sockaddr_in*>(&ep.address)->sin_addr;
    m.imr_interface.s_addr = htonl(INADDR_ANY);
    rc = setsockopt(fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &m, sizeof m);
  } else {
    ipv6_mreq m{};
    m.ipv6mr_multiaddr = reinterpret_cast<const sockaddr_in6*>(&ep.address)->sin6_addr;
    m.ipv6mr_interface = 0;
    rc = setsockopt(fd, IPPROTO_IPV6, IPV6_JOIN_GROUP, &m, sizeof m);
  }
  if (rc != 0) throw std::runtime_error("cannot join " + ep.text + ": " + std::strerror(errno));
  return fd;
}

class Listener {
 public:
  explicit Listener(const Options& o) : opt_(o) {
    if (!o.tum.empty()) {
      tum_.open(o.tum);
      if (!tum_) throw std::runtime_error("cannot write " + o.tum);
    }
  }

  void handle(ByteSpan data, TimeNs now) {
    ++datagrams_;
    if (opt_.format != "mavlink" && looks_like_pose_message(data)) {
      const auto m = decode_pose_message(data);
      if (!m) {
        ++errors_[std::string("linsd: ") + to_string(m.error())];
        return;
      }
      report_gap(linsd_seq_.record(m->sequence), "linsd");
      emit(m->pose, m->sequence, now);
      return;
    }
    if (opt_.format != "mavlink" && looks_like_status_message(data)) {
      handle_status(data);
      return;
    }
    if (opt_.format == "linsd" || data.empty() || data[0] != kMavlinkStxV2) {
      ++errors_["unrecognised datagram"];
      return;
    }
    while (!data.empty()) {  // a datagram may carry several frames
      const auto f = parse_mavlink_frame(data);
      if (!f) {
        ++errors_[std::string("mavlink: ") + to_string(f.error())];
        return;
      }
      handle_mavlink(*f, now);
      data = data.subspan(f->frame_size);
    }
  }

  void report(const char* when) const {
    const listen::SequenceTracker& s = linsd_seq_.received() > 0 ? linsd_seq_ : mav_seq_;
    std::fprintf(stderr,
                 "[%s] datagrams=%llu poses=%llu status=%llu heartbeats=%llu gaps=%llu "
                 "missing=%llu reordered=%llu latency %s\n",
                 when, ull(datagrams_), ull(poses_), ull(status_), ull(heartbeats_), ull(s.gaps()),
                 ull(s.missing()), ull(s.duplicates_or_reordered()), latency_.summary().c_str());
    for (const auto& [what, n] : errors_)
      std::fprintf(stderr, "[%s]   %s: %llu\n", when, what.c_str(), ull(n));
  }

  /// The final counters as one flat JSON object (--report).
  void write_report(const std::string& path) const {
    const bool linsd = linsd_seq_.received() > 0 || mav_seq_.received() == 0;
    const listen::SequenceTracker& s = linsd ? linsd_seq_ : mav_seq_;
    std::uint64_t errors = 0;
    for (const auto& e : errors_) errors += e.second;
    const double mx = latency_.count() > 0 ? latency_.quantile(1.0) : 0.0;
    std::ofstream out(path);
    char buf[1024];
    std::snprintf(buf, sizeof buf,
                  "{\"protocol\": \"%s\", \"datagrams\": %llu, \"poses\": %llu, "
                  "\"status\": %llu, "
                  "\"heartbeats\": %llu, \"errors\": %llu, \"first_sequence\": %llu, "
                  "\"last_sequence\": %llu, \"gaps\": %llu, \"missing\": %llu, "
                  "\"reordered\": %llu, \"latency_n\": %zu, \"latency_p50_ms\": %.6f, "
                  "\"latency_p99_ms\": %.6f, \"latency_max_ms\": %.6f}\n",
                  linsd ? "linsd" : "mavlink", ull(datagrams_), ull(poses_), ull(status_),
                  ull(heartbeats_), ull(errors), ull(s.first()), ull(s.last()), ull(s.gaps()),
                  ull(s.missing()), ull(s.duplicates_or_reordered()), latency_.count(),
                  latency_.quantile(0.5) * 1e3, latency_.quantile(0.99) * 1e3, mx * 1e3);
    out << buf;
    if (!out) throw std::runtime_error("cannot write " + path);
  }

  [[nodiscard]] std::uint64_t poses() const noexcept { return poses_; }

 private:
  static unsigned long long ull(std::uint64_t v) { return v; }

  /// linsd status message (no pose to send): counted and printed; its sequence is its own.
  void handle_status(ByteSpan data) {
    const auto m = decode_status_message(data);
    if (!m) {
      ++errors_[std::string("linsd status: ") + to_string(m.error())];
      return;
    }
    ++status_;
    if (!opt_.quiet) {
      const auto ms = [](std::uint32_t v) {
        return v == kSilentNever ? std::string("never") : std::to_string(v) + " ms";
      };
      std::printf("%llu status %s imu %s lidar %s\n", ull(m->sequence),
                  m->state == StreamState::kNoImuYet ? "no-imu-yet" : "imu-lost",
                  ms(m->imu_silent_ms).c_str(), ms(m->lidar_silent_ms).c_str());
    }
  }

  void handle_mavlink(const MavlinkFrame& f, TimeNs now) {
    report_gap(mav_seq_.record(f.header.sequence), "mavlink");
    if (f.message_id == kMavlinkMsgIdHeartbeat) {
      ++heartbeats_;
      return;
    }
    const auto o = decode_odometry_payload(f.payload);
    if (!o) {
      ++errors_["mavlink: bad odometry payload"];
      return;
    }
    emit(pose_from_odometry(*o), f.header.sequence, now);
  }

  void report_gap(std::uint64_t lost, const char* what) {
    if (lost > 0 && !opt_.quiet)
      std::fprintf(stderr, "gap: %llu %s message(s) missing\n", ull(lost), what);
  }

  void emit(const PoseSample& p, std::uint64_t seq, TimeNs now) {
    ++poses_;
    latency_.add(to_seconds(now - p.time));
    const auto& q = p.orientation;
    if (tum_.is_open()) {
      lins::trajectory::LineBuffer line;
      const std::size_t n = lins::trajectory::format_tum_line(
          p.time, {p.position[0], p.position[1], p.position[2]}, {q[0], q[1], q[2], q[3]}, line);
      tum_.write(line.data(), static_cast<std::streamsize>(n));
    }
    if (!opt_.quiet) {
      std::printf("%llu %.6f %-12s %.3f %.3f %.3f  q %.4f %.4f %.4f %.4f\n", ull(seq),
                  to_seconds(p.time), to_string(p.status), p.position[0], p.position[1],
                  p.position[2], q[0], q[1], q[2], q[3]);
    }
  }

  Options opt_;
  std::ofstream tum_;
  listen::SequenceTracker linsd_seq_{32};
  listen::SequenceTracker mav_seq_{8};
  listen::LatencyStats latency_;
  std::uint64_t datagrams_ = 0;
  std::uint64_t poses_ = 0;
  std::uint64_t heartbeats_ = 0;
  std::uint64_t status_ = 0;  ///< linsd status messages (no pose to send)
  std::map<std::string, std::uint64_t> errors_;
};

bool parse_options(int argc, char** argv, Options& o) {
  po::options_description desc("lins-listen: subscribe to the linsd pose stream");
  desc.add_options()("help,h", "this help")("listen,l",
                                            po::value(&o.listen)->default_value(o.listen),
                                            "address:port to bind (multicast group: joined)")(
      "format", po::value(&o.format)->default_value(o.format), "auto | linsd | mavlink")(
      "tum", po::value(&o.tum), "write the poses as TUM (time x y z qx qy qz qw) to FILE")(
      "report", po::value(&o.report),
      "at the end write the counters (sequence range, gaps, latency) as JSON to FILE")(
      "quiet,q", po::bool_switch(&o.quiet), "do not print poses")(
      "count,n", po::value(&o.count)->default_value(0), "stop after N poses (0 = never)")(
      "duration", po::value(&o.duration)->default_value(0.0), "stop after S seconds (0 = never)")(
      "stats-interval", po::value(&o.stats_interval)->default_value(5.0),
      "seconds between reports (0 = only at the end)");
  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, desc), vm);
  po::notify(vm);
  if (vm.count("help") != 0U) {
    std::cout << desc << '\n';
    return false;
  }
  if (o.format != "auto" && o.format != "linsd" && o.format != "mavlink") {
    throw std::invalid_argument("--format must be auto, linsd or mavlink");
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  try {
    if (!parse_options(argc, argv, opt)) return 0;
    const UdpEndpoint ep = resolve_udp_endpoint(opt.listen);
    const int fd = open_socket(ep);
    Listener listener(opt);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const auto start = std::chrono::steady_clock::now();
    auto next_report = start + std::chrono::duration<double>(opt.stats_interval);
    std::array<std::uint8_t, 65536> buf{};
    while (g_stop == 0) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 200) == 1) {
        const ssize_t n = ::recv(fd, buf.data(), buf.size(), 0);
        if (n >= 0)
          listener.handle(ByteSpan(buf.data(), static_cast<std::size_t>(n)), realtime_now());
      }
      const auto now = std::chrono::steady_clock::now();
      if (opt.stats_interval > 0 && now >= next_report) {
        listener.report("periodic");
        next_report = now + std::chrono::duration<double>(opt.stats_interval);
      }
      if (opt.count > 0 && listener.poses() >= opt.count) break;
      if (opt.duration > 0 && now - start >= std::chrono::duration<double>(opt.duration)) break;
    }
    listener.report("final");
    if (!opt.report.empty()) listener.write_report(opt.report);
    ::close(fd);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lins-listen: %s\n", e.what());
    return 2;
  }
  return 0;
}
