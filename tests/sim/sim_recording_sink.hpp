// A SimSink that keeps everything in memory, for comparing runs.
#pragma once

#include <cstdint>
#include <vector>

#include "tools/lins-sim/simulator.hpp"

namespace lins::sim::test {

struct RecordedDatagram {
  TimeNs receive_time = 0;
  std::uint16_t dst_port = 0;
  bool is_data = false;
  std::uint64_t index = 0;
  std::vector<std::uint8_t> bytes;
};

struct RecordedFrame {
  std::uint64_t index = 0;
  TimeNs sample_time = 0;
  TimeNs receive_time = 0;
  std::uint16_t counter = 0;
  bool dropped = false;
  std::vector<std::uint8_t> bytes;
  ImuReading reading;
};

class RecordingSink final : public SimSink {
 public:
  void on_datagram(const Datagram& d) override;
  void on_imu(const ImuFrame& f) override;

  std::vector<RecordedDatagram> datagrams;
  std::vector<RecordedFrame> frames;
};

/// A short run with the given options (seconds, faults ...) recorded in memory.
SimSummary record(const SimOptions& options, RecordingSink& sink);

}  // namespace lins::sim::test
