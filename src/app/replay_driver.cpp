#include "replay_driver.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <fstream>

#include "lins/common/steady_clock.hpp"
#include "lins/io/mtb_source.hpp"
#include "processing_chain.hpp"
#include "replay_sources.hpp"
#include "run_outputs.hpp"
#include "run_stats.hpp"
#include "lins/frontend/imu_front_end.hpp"
#include "lins/frontend/lidar_front_end.hpp"
#include "threaded_pipeline.hpp"

namespace lins::app {
namespace {

/// The deterministic replay: one thread, lidar datagrams and IMU samples merged by time.
class DeterministicReplay {
 public:
  DeterministicReplay(const CliOptions& o, const Config& c, HeldSource& lidar, HeldSource& imu,
                      ReplayOutputs& out)
      : lidar_(lidar),
        imu_(imu),
        lidar_fe_(c),
        imu_fe_(c),
        chain_(c, lidar_fe_.geometry()),
        out_(out),
        output_(out.publisher.get(), out.poses.get(), out.poses_covariance.get()),
        progress_(o.progress) {}

  void run() {
    anchor_imu_clock();
    for (;;) {
      fill_imu();
      const bool have_lidar = lidar_.peek();
      if (imu_queue_.empty() && !have_lidar) break;
      if (!imu_queue_.empty() &&
          (!have_lidar || imu_queue_.front().time <= lidar_.record().receive_time +
                                                         lidar_fe_.clock().receive_correction_ns)) {
        deliver_imu();
      } else {
        deliver_lidar();
      }
    }
    while (auto s = lidar_fe_.flush()) pending_.push_back(*s);  // the reorder window holds two
    while (!pending_.empty()) process_front_scan();
    progress_.finish();
    fill_stats();
  }

 private:
  void anchor_imu_clock() {
    // A raw .mtb log has no receive times: its SampleTimeFine starts at the first lidar time.
    if (imu_.peek() && imu_.record().receive_time == 0 && lidar_.peek()) {
      imu_fe_.set_replay_anchor(lidar_.record().receive_time);
    }
  }

  void fill_imu() {
    while (imu_queue_.empty() && imu_.peek()) {
      imu_fe_.process(imu_.record(), [this](const ImuSample& s) { imu_queue_.push_back(s); });
      imu_.consume();
    }
  }

  void deliver_imu() {
    const ImuSample s = imu_queue_.front();
    imu_queue_.pop_front();
    chain_.process_imu(s);
    last_imu_time_ = s.time;
    const std::int64_t t0 = steady_ns();
    (void)output_.process_imu(s, s.time);
    out_.stats.add_output_ns(steady_ns() - t0);
    // The estimator wants every IMU sample up to a scan's end before the scan.
    while (!pending_.empty() && pending_.front().end_time < last_imu_time_) process_front_scan();
  }

  void deliver_lidar() {
    const io::SourceRecord& r = lidar_.record();
    progress_.update(r.receive_time, out_.stats.scans());
    for (auto scan = lidar_fe_.process(r); scan; scan = lidar_fe_.poll()) pending_.push_back(*scan);
    lidar_.consume();
    // Never hold every scan buffer waiting for IMU data (IMU log shorter or offset).
    while (pending_.size() + 1 >= lidar_fe_.assembler_pool_size()) process_front_scan();
  }

  void process_front_scan() {
    const Scan scan = pending_.front();
    pending_.pop_front();
    ScanRecord rec;
    const auto update = chain_.process_scan(scan, rec);
    lidar_fe_.release(scan.pool_index);
    out_.stats.add_scan(rec);
    if (!update) return;
    output_.process_estimate(*update);
    out_.odometry->write(update->time, update->odometry_pose);
    if (chain_.mapping_enabled()) out_.mapped->write(update->time, update->mapped_pose);
  }

  void fill_stats() {
    RunStats& s = out_.stats;
    add_frontend_counters(s, lidar_fe_, imu_fe_);
    add_chain_counters(s, chain_);
    add_output_counters(s, output_);
    s.set_counter("pcap.filtered", lidar_.source().stats().filtered);
    s.set_counter("pcap.truncated", lidar_.source().stats().truncated);
    add_source_counters(s, "source.lidar", lidar_.stats());
    add_source_counters(s, "source.imu", imu_.stats());
    if (chain_.mapping_enabled()) chain_.mapper().save_map(out_.map_staging());
  }

  HeldSource& lidar_;
  HeldSource& imu_;
  LidarFrontEnd lidar_fe_;
  ImuFrontEnd imu_fe_;
  EstimationChain chain_;
  ReplayOutputs& out_;
  OutputStage output_;
  ProgressLine progress_;
  std::deque<ImuSample> imu_queue_;
  std::deque<Scan> pending_;
  TimeNs last_imu_time_ = 0;
};

/// linsd replay without --deterministic: the threaded wiring, from the inputs run_replay opened.
void run_threaded_replay(const CliOptions& o, const Config& c, HeldSource& lidar, HeldSource& imu,
                         ReplayOutputs& out) {
  PipelineOptions po;
  po.speed = o.speed;
  po.realtime = o.realtime;
  // A raw .mtb log has no receive times: anchor its SampleTimeFine at the first lidar time
  // (peeked: the capture is read once, so a FIFO works).
  const TimeNs anchor = lidar.peek() ? lidar.record().receive_time : 0;
  bool anchored = false;
  po.on_imu_record = [anchor, anchored](io::SourceRecord& r, ImuFrontEnd& fe) mutable {
    if (!anchored && r.receive_time == 0) fe.set_replay_anchor(anchor);
    anchored = true;
  };
  PipelineSinks sinks;
  sinks.publisher = out.publisher.get();
  sinks.poses = out.poses.get();
  sinks.poses_covariance = out.poses_covariance.get();
  sinks.odometry = out.odometry.get();
  sinks.mapped = out.mapped.get();
  const std::atomic<bool> never{false};
  run_threaded_pipeline(
      c, po, lidar, imu, sinks, never, out.stats,
      [&out](const EstimationChain& chain) {
        if (chain.mapping_enabled()) chain.mapper().save_map(out.map_staging());
      });
}

/// Why a finished replay is not a result (empty = it is).
std::string replay_failure(const CliOptions& o, const HeldSource& lidar, const HeldSource& imu,
                           const RunStats& stats) {
  if (lidar.failed()) return o.lidar.string() + ": the capture has a corrupt record (above)";
  if (imu.failed()) return o.imu.string() + ": the IMU log has a corrupt record (above)";
  if (stats.counter("imu.samples") == 0) {
    return o.imu.string() + ": no IMU sample decoded (no MTData2 message with inertial data)";
  }
  if (stats.scans() == 0) return o.lidar.string() + ": no scan assembled";
  return {};
}

}  // namespace

int run_replay(const CliOptions& o, const Config& c) {
  // Each input is opened once (FIFOs and pipes work), before anything is written, so that a
  // missing or malformed file fails with its own error.
  HeldSource lidar(open_lidar_capture(o.lidar, c.lidar));
  HeldSource imu(io::open_serial_log(o.imu));
  std::filesystem::create_directories(o.out_dir);
  ReplayOutputs out(o.out_dir, c, o.publish.has_value());
  const auto wall0 = std::chrono::steady_clock::now();
  if (o.deterministic) {
    DeterministicReplay(o, c, lidar, imu, out).run();
  } else {
    run_threaded_replay(o, c, lidar, imu, out);
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  out.stats.set_value("wall_time_s", wall_s);
  spdlog::info("replay done in {:.2f} s: {}", wall_s, out.stats.summary());
  if (const std::string why = replay_failure(o, lidar, imu, out.stats); !why.empty()) {
    // Nothing is renamed into place: an earlier run's outputs in --out stay as they were.
    spdlog::error("{}; no output written to {}", why, o.out_dir.string());
    return 1;
  }
  out.finish();  // throws naming the file on a write error (main: exit 1)
  spdlog::info(
      "wrote {}/odometry.tum ({} poses), mapped.tum, poses.tum ({} poses), poses.cov, map.pcd, "
      "stats.json",
      o.out_dir.string(), out.odometry->lines(), out.poses->lines());
  return 0;
}

}  // namespace lins::app
