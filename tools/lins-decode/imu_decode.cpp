#include "imu_decode.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "drivers/xsens/imu_sample_extractor.hpp"
#include "drivers/xsens/mtdata2_decoder.hpp"
#include "drivers/xsens/xbus_framer.hpp"
#include "format.hpp"
#include "lins/io/mtb_source.hpp"

namespace lins::tools {
namespace {

using xsens::MtData2Field;
using xsens::MtData2Message;

struct ImuCounts {
  std::uint64_t frames = 0;
  std::uint64_t mtdata2 = 0;
  std::uint64_t other = 0;
  std::uint64_t decode_errors = 0;
  std::uint64_t counter_gaps = 0;      ///< PacketCounter jumps (messages in between lost)
  std::uint64_t missing_messages = 0;  ///< sum of the forward jumps
  bool have_counter = false;
  xsens::PacketCounterUnwrapper counter;  ///< the daemon's unwrapping rule (half range)
  bool have_stf = false;
  std::uint32_t last_stf = 0;
  std::vector<std::uint32_t> stf_steps;  ///< consecutive SampleTimeFine steps (ticks, 10 kHz)
};

std::string opt_u(bool present, std::uint64_t v) {
  return present ? std::to_string(v) : "";
}

// The shortest text that reads back to the same double (float32, fixed-point 12.20 / 16.32 and
// float64 payloads all survive a round trip through the CSV).
std::string vec(const MtData2Message& m, MtData2Field f, const xsens::Vec3d& v, char sep) {
  if (!m.has(f)) return sep == ',' ? ",," : "-";  // three empty CSV fields, or a dash
  char buf[96];
  char* p = buf;
  for (int i = 0; i < 3; ++i) {
    if (i > 0) *p++ = sep;
    p = std::to_chars(p, buf + sizeof buf, v[static_cast<std::size_t>(i)]).ptr;
  }
  return std::string(buf, p);
}

class ImuPrinter {
 public:
  ImuPrinter(std::ostream& out, bool csv) : out_(out), csv_(csv) {
    if (csv_) {
      out_ << "packet_counter,sample_time_fine,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z,"
              "receive_time,utc_time,status_word\n";
    }
  }
  void sample(const MtData2Message& m, TimeNs receive_time) {
    const bool utc = m.utc_valid();
    const std::string rx = receive_time != 0 ? format_seconds(receive_time) : "";
    const std::string utc_text = utc ? format_seconds(m.utc_time_ns) : "";
    const std::string pc = opt_u(m.has(MtData2Field::kPacketCounter), m.packet_counter);
    const std::string stf = opt_u(m.has(MtData2Field::kSampleTimeFine), m.sample_time_fine);
    const std::string sw = opt_u(m.has(MtData2Field::kStatusWord), m.status_word);
    if (csv_) {
      out_ << pc << ',' << stf << ',' << vec(m, MtData2Field::kAcceleration, m.acceleration, ',')
           << ',' << vec(m, MtData2Field::kRateOfTurn, m.rate_of_turn, ',') << ',' << rx << ','
           << utc_text << ',' << sw << '\n';
      return;
    }
    out_ << "mtdata2 counter=" << (pc.empty() ? "-" : pc) << " stf=" << (stf.empty() ? "-" : stf)
         << " acc=" << vec(m, MtData2Field::kAcceleration, m.acceleration, ' ')
         << " gyr=" << vec(m, MtData2Field::kRateOfTurn, m.rate_of_turn, ' ');
    if (utc) out_ << " utc=" << utc_text;
    if (!rx.empty()) out_ << " rx=" << rx;
    out_ << '\n';
  }
  void other(const xsens::XbusFrame& f) {
    if (csv_) return;
    char buf[64];
    std::snprintf(buf, sizeof buf, "frame bid=0x%02X mid=0x%02X length=%zu\n", f.bid, f.mid,
                  f.payload.size());
    out_ << buf;
  }

 private:
  std::ostream& out_;
  bool csv_;
};

void track(ImuCounts& c, const MtData2Message& m) {
  if (m.has(MtData2Field::kPacketCounter)) {
    (void)c.counter.unwrap(m.packet_counter);
    const std::int64_t step = c.counter.last_step();
    if (c.have_counter && step != 1) {
      ++c.counter_gaps;
      if (step > 1) c.missing_messages += static_cast<std::uint64_t>(step - 1);
    }
    c.have_counter = true;
  }
  if (m.has(MtData2Field::kSampleTimeFine)) {
    if (c.have_stf) c.stf_steps.push_back(m.sample_time_fine - c.last_stf);
    c.have_stf = true;
    c.last_stf = m.sample_time_fine;
  }
}

void print_summary(std::ostream& err, const io::Source& src, const xsens::XbusFramerStats& fs,
                   const ImuCounts& c) {
  err << "lins-decode: " << src.name() << "\n"
      << "  bytes: " << src.stats().bytes << " in " << src.stats().records << " records"
      << (src.stats().truncated > 0 ? " (cut-off last record ignored)" : "") << "\n"
      << "  frames: " << c.frames << " (" << c.mtdata2 << " MTData2, " << c.other << " other), "
      << fs.bad_checksums << " bad checksums, " << fs.resyncs << " resyncs, " << fs.garbage_bytes
      << " garbage bytes, " << fs.truncated_at_end << " incomplete at end\n"
      << "  MTData2 decode errors: " << c.decode_errors << "\n"
      << "  packet counter: " << c.counter_gaps << " gaps, " << c.missing_messages
      << " messages missing\n";
  if (!c.stf_steps.empty()) {
    auto steps = c.stf_steps;  // the median step is robust to gaps and reordered samples
    std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                     steps.end());
    const std::uint32_t median = steps[steps.size() / 2];
    char rate[64];
    std::snprintf(rate, sizeof rate, "%.1f Hz (median step %u ticks)",
                  median > 0 ? 10000.0 / median : 0.0, median);
    err << "  sample rate (SampleTimeFine): " << rate << "\n";
  }
}

}  // namespace

int decode_imu_log(const std::filesystem::path& log, bool csv, std::ostream& out,
                   std::ostream& err) {
  const auto src = io::open_serial_log(log);
  xsens::XbusFramer framer;
  ImuPrinter printer(out, csv);
  ImuCounts counts;
  TimeNs receive_time = 0;
  const auto on_frame = [&](const xsens::XbusFrame& f) {
    ++counts.frames;
    if (f.mid != xsens::mid::kMtData2) {
      ++counts.other;
      printer.other(f);
      return;
    }
    const auto m = xsens::decode_mtdata2(f.payload);
    if (!m) {
      ++counts.decode_errors;
      return;
    }
    ++counts.mtdata2;
    track(counts, *m);
    printer.sample(*m, receive_time);
  };
  io::SourceRecord rec;
  while (src->read(rec, std::chrono::milliseconds(0)) == io::ReadStatus::kOk) {
    receive_time = rec.receive_time;
    framer.push(rec.data, on_frame);
  }
  framer.finish();
  xsens::XbusFrame f;
  while (framer.next(f)) on_frame(f);
  out.flush();
  print_summary(err, *src, framer.stats(), counts);
  return counts.mtdata2 > 0 ? 0 : 1;
}

}  // namespace lins::tools
