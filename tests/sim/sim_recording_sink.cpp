#include "sim_recording_sink.hpp"

namespace lins::sim::test {

void RecordingSink::on_datagram(const Datagram& d) {
  datagrams.push_back(
      {d.receive_time, d.dst_port, d.is_data, d.data_index,
       std::vector<std::uint8_t>(d.bytes.begin(),
                                 d.bytes.begin() + static_cast<std::ptrdiff_t>(d.size))});
}

void RecordingSink::on_imu(const ImuFrame& f) {
  frames.push_back({f.index, f.sample_time, f.receive_time, f.counter, f.dropped,
                    std::vector<std::uint8_t>(
                        f.bytes.begin(), f.bytes.begin() + static_cast<std::ptrdiff_t>(f.size)),
                    f.reading});
}

SimSummary record(const SimOptions& options, RecordingSink& sink) {
  return run_simulation(options, sink);
}

}  // namespace lins::sim::test
