#include "threaded_pipeline.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <mutex>
#include <optional>
#include <thread>

#include "lins/common/steady_clock.hpp"
#include "lins/frontend/imu_front_end.hpp"
#include "lins/frontend/lidar_front_end.hpp"
#include "sensor_watch.hpp"

namespace lins::app {
namespace {

using namespace std::chrono_literals;
using pipeline::OverflowPolicy;
using pipeline::PushResult;
using pipeline::SpscRing;

/// Replay pacing: data time t is due at wall start + (t - t0) / speed.
class Pacer {
 public:
  explicit Pacer(double speed) : speed_(speed) {}
  void wait_until_due(TimeNs t) {
    if (speed_ <= 0.0 || t == 0) return;
    TimeNs t0 = t0_.load(std::memory_order_acquire);
    if (t0 == 0) {
      TimeNs expected = 0;
      t0_.compare_exchange_strong(expected, t, std::memory_order_acq_rel);
      t0 = t0_.load(std::memory_order_acquire);
    }
    const auto due = start_ + std::chrono::nanoseconds(
                                  static_cast<std::int64_t>(static_cast<double>(t - t0) / speed_));
    std::this_thread::sleep_until(due);
  }

 private:
  double speed_;
  std::atomic<TimeNs> t0_{0};
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// An IMU sample on its way to the output thread, stamped when its frame was complete at the
/// source (steady clock) for the frame -> datagram latency figure.
struct TimedImu {
  ImuSample sample;
  std::int64_t ready_ns = 0;
};

class ThreadedPipeline {
 public:
  ThreadedPipeline(const Config& c, const PipelineOptions& o, io::Source& lidar, io::Source& imu,
           const PipelineSinks& sinks, const std::atomic<bool>& stop)
      : opt_(o),
        lidar_src_(lidar),
        imu_src_(imu),
        sinks_(sinks),
        stop_(stop),
        lidar_fe_(c),
        imu_fe_(c),
        chain_(c, lidar_fe_.geometry()),
        output_(sinks.publisher, sinks.poses, sinks.poses_covariance),
        pacer_(o.speed),
        scans_(o.scan_ring, o.live ? OverflowPolicy::kDropNewest : OverflowPolicy::kBlock, 5s),
        released_(64, OverflowPolicy::kDropNewest),
        est_imu_(o.imu_ring, o.live ? OverflowPolicy::kDropOldest : OverflowPolicy::kBlock, 1s),
        out_imu_(o.imu_ring, o.live ? OverflowPolicy::kDropOldest : OverflowPolicy::kBlock, 1s),
        odometry_(o.update_ring, OverflowPolicy::kDropOldest),
        corrections_(o.update_ring, OverflowPolicy::kDropOldest),
        to_mapping_(o.mapping_jobs, OverflowPolicy::kDropNewest),
        free_jobs_(o.mapping_jobs, OverflowPolicy::kDropNewest) {
    jobs_.reserve(o.mapping_jobs);
    for (std::size_t i = 0; i < o.mapping_jobs; ++i) {
      jobs_.emplace_back(chain_.job_capacity());
      (void)free_jobs_.push(static_cast<std::uint16_t>(i));
    }
  }

  void run(RunStats& stats, const std::function<void(const EstimationChain&)>& at_end) {
    pipeline::RealtimeResult rt;
    pipeline::apply_memory_lock(opt_.realtime.mlockall, rt);
    std::thread lidar_thread([this] { lidar_rx(); });
    std::thread imu_thread([this] { imu_rx(); });
    std::thread est_thread([this] { estimator(); });
    // mapping.enabled false: no mapping thread at all (the estimator reports the ring depths).
    std::thread map_thread;
    if (chain_.mapping_enabled()) map_thread = std::thread([this] { mapping(); });
    std::thread out_thread([this] { output(); });
    lidar_thread.join();
    imu_thread.join();
    est_thread.join();
    if (map_thread.joinable()) map_thread.join();
    out_thread.join();
    for (const auto& w : rt.warnings) spdlog::warn("{}", w);
    for (const auto& w : thread_warnings_) spdlog::warn("{}", w);
    collect(stats);
    if (at_end) at_end(chain_);
  }

 private:
  bool stopping() const { return stop_.load(std::memory_order_acquire); }

  void apply_rt(const char* name, const pipeline::ThreadRealtime& t) {
    pipeline::RealtimeResult r;
    pipeline::apply_thread_realtime(name, t, r);
    if (!r.warnings.empty()) {
      const std::lock_guard<std::mutex> lock(warn_mutex_);
      for (auto& w : r.warnings) thread_warnings_.push_back(std::move(w));
    }
  }

  void lidar_rx() {
    apply_rt("lins-lidar-rx", opt_.realtime.lidar_rx);
    SourceCounterLog lidar_log(std::string(lidar_src_.name()));
    SourceCounterLog aux_log(opt_.lidar_aux != nullptr ? std::string(opt_.lidar_aux->name()) : "");
    io::SourceRecord r;
    while (!stopping()) {
      std::uint16_t idx = 0;
      while (released_.try_pop(idx)) lidar_fe_.release(idx);
      if (opt_.lidar_aux != nullptr && opt_.lidar_aux->read(r, 0ms) == io::ReadStatus::kOk) {
        (void)lidar_fe_.process(r);
      }
      const io::ReadStatus st = lidar_src_.read(r, 100ms);
      if (st == io::ReadStatus::kOk) last_lidar_ns_.store(steady_ns(), std::memory_order_relaxed);
      lidar_log.maybe_log(lidar_src_.stats(), std::chrono::steady_clock::now());
      if (opt_.lidar_aux != nullptr)
        aux_log.maybe_log(opt_.lidar_aux->stats(), std::chrono::steady_clock::now());
      if (st == io::ReadStatus::kEndOfStream) break;
      if (st != io::ReadStatus::kOk) continue;
      pacer_.wait_until_due(r.receive_time);
      for (auto scan = lidar_fe_.process(r); scan; scan = lidar_fe_.poll()) hand_over(*scan);
    }
    while (auto scan = lidar_fe_.flush()) hand_over(*scan);  // the reorder window holds two
    lidar_done_.store(true, std::memory_order_release);
  }

  void hand_over(const Scan& scan) {
    // A dropped scan's buffer goes straight back to the assembler's pool.
    if (scans_.push(scan) == PushResult::kDroppedNewest) lidar_fe_.release(scan.pool_index);
  }

  void imu_rx() {
    apply_rt("lins-imu-rx", opt_.realtime.imu_rx);
    SourceCounterLog imu_log(std::string(imu_src_.name()));
    io::SourceRecord r;
    while (!stopping()) {
      const io::ReadStatus st = imu_src_.read(r, 100ms);
      imu_log.maybe_log(imu_src_.stats(), std::chrono::steady_clock::now());
      imu_reconnects_.store(imu_src_.stats().reconnects, std::memory_order_relaxed);
      if (st == io::ReadStatus::kEndOfStream) break;
      if (st != io::ReadStatus::kOk) continue;
      if (opt_.on_imu_record) opt_.on_imu_record(r, imu_fe_);
      imu_fe_.process(r, [this](const ImuSample& s) {
        pacer_.wait_until_due(s.time);  // replay: the frame is complete at its due time
        (void)est_imu_.push(s);
        (void)out_imu_.push(TimedImu{s, steady_ns()});
      });
    }
    imu_done_.store(true, std::memory_order_release);
  }

  void estimator() {
    apply_rt("lins-estimator", opt_.realtime.estimator);
    std::optional<Scan> held;
    TimeNs last_imu = 0;
    const auto take_imu = [&](const ImuSample& s) {
      chain_.process_imu(s);
      last_imu = s.time;
      imu_watermark_.store(s.time, std::memory_order_release);
    };
    for (;;) {
      if (!held) {
        Scan scan;
        if (scans_.try_pop(scan)) held = scan;
      }
      // IMU up to the first sample after the held scan's end, no further: LIO needs no more for
      // this scan, and the ring's back-pressure keeps a replayed IMU log level with the lidar
      // (a free-running reader would overflow the filter's IMU buffer at --speed max).
      ImuSample s;
      while (held && last_imu <= held->end_time && est_imu_.try_pop(s)) take_imu(s);
      const bool imu_over =
          imu_done_.load(std::memory_order_acquire) && est_imu_.size_approx() == 0;
      if (held && (held->end_time < last_imu || imu_over || stopping())) {
        process_scan(*held);
        held.reset();
        continue;
      }
      if (!held && (lidar_done_.load(std::memory_order_acquire) || stopping()) &&
          scans_.size_approx() == 0) {
        break;
      }
      if (!held) {
        Scan scan;
        if (scans_.pop_wait(scan, 5ms)) held = scan;
      } else if (est_imu_.pop_wait(s, 5ms)) {
        take_imu(s);
      }
    }
    est_done_.store(true, std::memory_order_release);
    if (!chain_.mapping_enabled()) map_done_.store(true, std::memory_order_release);
  }

  /// A free mapping job: live takes one only if the mapper keeps up (else the scan is not
  /// mapped, counted); replay waits for one so no scan goes unmapped.
  std::optional<std::uint16_t> free_job() {
    std::uint16_t j = 0;
    if (free_jobs_.try_pop(j)) return j;
    if (!opt_.live) {
      while (!stopping()) {
        if (free_jobs_.pop_wait(j, 100ms)) return j;
      }
    }
    ++mapping_skipped_;
    return std::nullopt;
  }

  void process_scan(const Scan& scan) {
    ScanRecord rec;
    const std::optional<std::uint16_t> job =
        chain_.mapping_enabled() ? free_job() : std::optional<std::uint16_t>{};
    MappingJob& target = job ? jobs_[*job] : spare_job_;
    const auto o = chain_.process_odometry(scan, rec, target);
    (void)released_.push(scan.pool_index);
    est_stats_.add_scan(rec);
    if (o) {
      (void)odometry_.push(*o);
      if (sinks_.odometry != nullptr) sinks_.odometry->write(o->time, o->pose);
    }
    if (job && (!o || to_mapping_.push(*job) != PushResult::kPushed)) (void)free_jobs_.push(*job);
    if (opt_.on_scan_processed) opt_.on_scan_processed(est_stats_.scans());
    if (est_stats_.scans() % kDepthReportScans == 0) {
      if (chain_.mapping_enabled()) {
        depth_report_due_.store(true, std::memory_order_release);
      } else {
        report_depths();
      }
    }
  }

  /// Every kDepthReportScans scans: the most elements each ring held in that window, so a long
  /// run shows whether any queue grows (docs/reliability.md, "Long runs"). Logged by the
  /// mapping thread, the one with the most slack, so that formatting and writing the line
  /// never delays the estimator or the output.
  void report_depths() {
    spdlog::info(
        "ring depth max over the last {} scans: scans {}/{} estimator_imu {}/{} output_imu {}/{} "
        "odometry {}/{} corrections {}/{} mapping_jobs {}/{}",
        kDepthReportScans, scans_.take_window_max_depth(), scans_.capacity(),
        est_imu_.take_window_max_depth(), est_imu_.capacity(), out_imu_.take_window_max_depth(),
        out_imu_.capacity(), odometry_.take_window_max_depth(), odometry_.capacity(),
        corrections_.take_window_max_depth(), corrections_.capacity(),
        to_mapping_.take_window_max_depth(), to_mapping_.capacity());
  }

  void mapping() {
    apply_rt("lins-mapping", opt_.realtime.mapping);
    for (;;) {
      if (depth_report_due_.exchange(false, std::memory_order_acq_rel)) report_depths();
      if (opt_.save_request != nullptr && opt_.on_save_request &&
          opt_.save_request->exchange(false, std::memory_order_acq_rel)) {
        opt_.on_save_request(chain_);  // allocates and writes a file: on request only
      }
      std::uint16_t j = 0;
      if (to_mapping_.pop_wait(j, 20ms)) {
        const mapping::MappingOutput m = chain_.process_mapping(jobs_[j]);
        (void)free_jobs_.push(j);
        map_stats_.add_mapping_ns(m.process_ns);
        (void)corrections_.push(m);
        if (sinks_.mapped != nullptr) sinks_.mapped->write(m.time, m.pose);
      } else if (est_done_.load(std::memory_order_acquire) && to_mapping_.size_approx() == 0) {
        break;
      }
    }
    map_done_.store(true, std::memory_order_release);
  }

  /// Replay faster than real time: a pose is published only once the estimator has taken the
  /// IMU up to its time (as the deterministic replay orders them), so the output never runs
  /// ahead of the estimates. Live and real-time replay never wait (latency).
  [[nodiscard]] bool output_must_wait(const ImuSample& s) const {
    const bool faster_than_real_time = !opt_.live && (opt_.speed == 0.0 || opt_.speed > 1.0);
    return faster_than_real_time && !est_done_.load(std::memory_order_acquire) &&
           s.time > imu_watermark_.load(std::memory_order_acquire);
  }

  void output() {
    apply_rt("lins-output", opt_.realtime.output);
    const auto period =
        sinks_.notifier != nullptr ? sinks_.notifier->watchdog_period() : std::nullopt;
    auto next_ping = std::chrono::steady_clock::now();
    TimedImu t;
    bool have_sample = false;
    SensorWatch watch(start_ns_);
    for (;;) {
      OdometryUpdate o;
      while (odometry_.try_pop(o)) output_.process_estimate(fuser_.on_odometry(o));
      mapping::MappingOutput m;
      while (corrections_.try_pop(m)) {
        if (const auto u = fuser_.on_mapping(m)) output_.process_estimate(*u);
      }
      if (!have_sample) have_sample = out_imu_.pop_wait(t, 20ms);
      if (have_sample && output_must_wait(t.sample)) {
        std::this_thread::sleep_for(50us);
      } else if (have_sample) {
        have_sample = false;
        const std::int64_t t0 = steady_ns();
        (void)output_.process_imu(t.sample, t0);
        const std::int64_t t1 = steady_ns();
        watch.on_pose(t1);
        out_stats_.add_output_ns(t1 - t0);
        out_stats_.add_imu_to_datagram_ns(t1 - t.ready_ns);
      } else if (map_done_.load(std::memory_order_acquire) && out_imu_.size_approx() == 0 &&
                 odometry_.size_approx() == 0 && corrections_.size_approx() == 0) {
        break;
      }
      if (sinks_.publisher != nullptr) sinks_.publisher->tick(steady_ns());
      if (opt_.live) publish_status(watch);
      if (period && std::chrono::steady_clock::now() >= next_ping) {
        sinks_.notifier->watchdog();  // the output thread's heartbeat
        next_ping = std::chrono::steady_clock::now() + *period / 2;
      }
    }
  }

  /// Live: no pose for a status period -> a status datagram (and sensor losses logged).
  void publish_status(SensorWatch& watch) {
    const TimeNs now = steady_ns();
    watch.set_imu_reconnects(imu_reconnects_.load(std::memory_order_relaxed));
    const auto status = watch.poll(now, last_lidar_ns_.load(std::memory_order_relaxed));
    if (status && sinks_.publisher != nullptr) (void)sinks_.publisher->publish_status(*status, now);
  }

  void collect(RunStats& s) {
    s.merge(est_stats_);
    s.merge(map_stats_);
    s.merge(out_stats_);
    add_frontend_counters(s, lidar_fe_, imu_fe_);
    add_chain_counters(s, chain_);
    const auto ring = [&s](const char* name, const pipeline::RingStats& r) {
      s.set_counter(std::string("ring.") + name + ".dropped_newest", r.dropped_newest);
      s.set_counter(std::string("ring.") + name + ".dropped_oldest", r.dropped_oldest);
      s.set_counter(std::string("ring.") + name + ".max_depth", r.max_depth);
    };
    ring("scans", scans_.stats());
    ring("estimator_imu", est_imu_.stats());
    ring("output_imu", out_imu_.stats());
    ring("odometry", odometry_.stats());
    ring("corrections", corrections_.stats());
    ring("mapping_jobs", to_mapping_.stats());
    s.set_counter("mapping.skipped_busy", mapping_skipped_);
    add_output_counters(s, output_);
    add_source_counters(s, "source.lidar", lidar_src_.stats());  // the rx threads have ended
    if (opt_.lidar_aux != nullptr)
      add_source_counters(s, "source.lidar_aux", opt_.lidar_aux->stats());
    add_source_counters(s, "source.imu", imu_src_.stats());
  }

  static constexpr std::uint64_t kDepthReportScans = 3000;  // 5 min of a 10 Hz lidar

  PipelineOptions opt_;
  io::Source& lidar_src_;
  io::Source& imu_src_;
  PipelineSinks sinks_;
  const std::atomic<bool>& stop_;
  LidarFrontEnd lidar_fe_;
  ImuFrontEnd imu_fe_;
  EstimationChain chain_;
  OutputStage output_;
  EstimateFuser fuser_;  // output thread only
  Pacer pacer_;
  SpscRing<Scan> scans_;                          // lidar_rx -> estimator
  SpscRing<std::uint16_t> released_;              // estimator -> lidar_rx (scan buffers)
  SpscRing<ImuSample> est_imu_;                   // imu_rx -> estimator
  SpscRing<TimedImu> out_imu_;                    // imu_rx -> output
  SpscRing<OdometryUpdate> odometry_;             // estimator -> output
  SpscRing<mapping::MappingOutput> corrections_;  // mapping -> output
  SpscRing<std::uint16_t> to_mapping_;            // estimator -> mapping (job index)
  SpscRing<std::uint16_t> free_jobs_;             // mapping -> estimator (job index)
  std::vector<MappingJob> jobs_;                  // allocated at start-up
  MappingJob spare_job_{chain_.job_capacity()};   // a scan that is not mapped (live, busy)
  std::atomic<bool> lidar_done_{false};
  std::atomic<bool> imu_done_{false};
  std::atomic<bool> est_done_{false};
  std::atomic<bool> map_done_{false};
  std::atomic<bool> depth_report_due_{false};  ///< set by the estimator, logged by mapping
  std::atomic<TimeNs> last_lidar_ns_{0};       // steady ns of the newest lidar datagram
  std::atomic<std::uint64_t> imu_reconnects_{0};  // the IMU source's reconnects (imu_rx writes)
  TimeNs start_ns_ = steady_ns();              // sources open, threads about to start
  std::atomic<TimeNs> imu_watermark_{0};       // newest IMU sample the estimator has taken
  std::uint64_t mapping_skipped_ = 0;          // estimator thread only
  RunStats est_stats_;                         // estimator thread only
  RunStats map_stats_;                         // mapping thread only
  RunStats out_stats_;                         // output thread only
  std::mutex warn_mutex_;
  std::vector<std::string> thread_warnings_;
};

}  // namespace

void run_threaded_pipeline(const Config& config, const PipelineOptions& options, io::Source& lidar,
                           io::Source& imu, const PipelineSinks& sinks,
                           const std::atomic<bool>& stop, RunStats& stats,
                           const std::function<void(const EstimationChain&)>& at_end) {
  auto p = std::make_unique<ThreadedPipeline>(config, options, lidar, imu, sinks, stop);
  p->run(stats, at_end);
}

}  // namespace lins::app
