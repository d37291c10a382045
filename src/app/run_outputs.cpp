#include "run_outputs.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace lins::app {

pipeline::PublisherConfig publisher_config(const Config& config) {
  pipeline::PublisherConfig p;
  for (const OutputStreamConfig& o : effective_output_streams(config.output)) {
    pipeline::StreamConfig s;
    s.destination = o.destination;
    s.serial = o.serial;
    s.baud = o.baud;
    s.format = pipeline::parse_pose_format(o.format);
    s.rate_hz = o.rate_hz;
    s.system_id = config.mavlink.system_id;
    s.component_id = config.mavlink.component_id;
    p.streams.push_back(s);
  }
  return p;
}

namespace {

std::string stream_where(const OutputStreamConfig& s) {
  return s.serial.empty() ? "udp " + s.destination
                          : "serial " + s.serial + " @ " + std::to_string(s.baud) + " baud";
}

/// Poses per second a stream sends: its rate_hz, at most the IMU rate (0 = the IMU rate).
double pose_rate(const OutputStreamConfig& s, double imu_rate_hz) {
  return s.rate_hz > 0.0 ? std::min(s.rate_hz, imu_rate_hz) : imu_rate_hz;
}

}  // namespace

std::vector<std::string> output_stream_warnings(const Config& config) {
  std::vector<std::string> w;
  const auto streams = effective_output_streams(config.output);
  const double imu = config.imu.rate_hz;
  char buf[512];
  for (std::size_t i = 0; i < streams.size(); ++i) {
    const OutputStreamConfig& s = streams[i];
    if (s.rate_hz > imu) {
      std::snprintf(buf, sizeof buf,
                    "output stream %zu (%s): rate_hz %g is above imu.rate_hz %g: every IMU sample "
                    "is sent (%g Hz)",
                    i, stream_where(s).c_str(), s.rate_hz, imu, imu);
      w.emplace_back(buf);
    }
    if (s.serial.empty()) continue;
    const auto format = pipeline::parse_pose_format(s.format);
    const double rate = pose_rate(s, imu);
    const double need = pipeline::stream_bytes_per_second(format, rate);
    const double line = static_cast<double>(s.baud) / 10.0;  // 8N1: 10 bits per byte
    if (need <= line) continue;
    const double fits = std::floor((line - pipeline::stream_bytes_per_second(format, 0.0)) /
                                   static_cast<double>(pipeline::pose_message_bytes(format)));
    std::snprintf(buf, sizeof buf,
                  "output stream %zu (%s): %s needs %zu B x %g Hz%s = %.0f B/s, the line carries "
                  "%.0f B/s (baud / 10): messages will be dropped; set rate_hz <= %.0f or a higher "
                  "baud",
                  i, stream_where(s).c_str(), s.format.c_str(), pipeline::pose_message_bytes(format),
                  rate, format == pipeline::PoseFormat::kMavlink ? " + 21 B/s heartbeat" : "", need,
                  line, std::max(0.0, fits));
    w.emplace_back(buf);
  }
  return w;
}

void log_output_streams(const Config& config) {
  const auto streams = effective_output_streams(config.output);
  if (!config.output.streams.empty()) {
    spdlog::info("linsd: output.streams is given: output.destination / output.format (the "
                 "one-stream shorthand) are not used");
  }
  for (std::size_t i = 0; i < streams.size(); ++i) {
    const OutputStreamConfig& s = streams[i];
    const std::string rate =
        s.rate_hz > 0.0 ? fmt::format("{} Hz", s.rate_hz) : std::string("every IMU sample");
    const std::string ids = s.format == "mavlink"
                                ? fmt::format(" (system id {}, component id {})",
                                              config.mavlink.system_id, config.mavlink.component_id)
                                : std::string();
    spdlog::info("linsd: output stream {}: {} -> {}{}, {}", i, s.format, stream_where(s), ids, rate);
  }
  for (const std::string& w : output_stream_warnings(config)) spdlog::warn("linsd: {}", w);
}

void add_publisher_counters(RunStats& s, const pipeline::PosePublisher& p) {
  const pipeline::PublisherStats t = p.stats();
  s.set_counter("publisher.sent", t.sent);
  s.set_counter("publisher.status_sent", t.status_sent);
  s.set_counter("publisher.heartbeats", t.heartbeats);
  s.set_counter("publisher.would_block", t.would_block);
  s.set_counter("publisher.send_errors", t.send_errors);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const pipeline::StreamStats st = p.stream(i).stats();
    const std::string k = "publisher.stream" + std::to_string(i) + ".";
    s.set_counter(k + "sent", st.sent);
    s.set_counter(k + "decimated", st.decimated);
    s.set_counter(k + "heartbeats", st.heartbeats);
    s.set_counter(k + "status_sent", st.status_sent);
    s.set_counter(k + "would_block", st.sink.would_block);
    s.set_counter(k + "partial_writes", st.sink.partial);
    s.set_counter(k + "send_errors", st.sink.send_errors);
  }
}

ReplayOutputs::ReplayOutputs(const std::filesystem::path& d, const Config& config, bool publish)
    : dir(d),
      odometry(std::make_unique<TumWriter>((d / "odometry.tum").string())),
      mapped(std::make_unique<TumWriter>((d / "mapped.tum").string())),
      poses(std::make_unique<TumWriter>((d / "poses.tum").string())),
      poses_covariance(std::make_unique<PoseCovarianceWriter>((d / "poses.cov").string())) {
  std::error_code ec;
  std::filesystem::remove(map_staging(), ec);  // a crashed run's leftover is not this run's map
  if (publish) {
    log_output_streams(config);
    publisher = std::make_unique<pipeline::PosePublisher>(publisher_config(config));
  }
}

ReplayOutputs::~ReplayOutputs() {
  std::error_code ec;
  std::filesystem::remove(map_staging(), ec);  // the TUM writers remove their own
}

std::filesystem::path ReplayOutputs::map_staging() const {
  return staging_path(dir / "map.pcd");
}

void ReplayOutputs::finish() {
  if (publisher) add_publisher_counters(stats, *publisher);
  AtomicFile js(dir / "stats.json");
  const std::string json = stats.to_json();
  js.write(json.data(), json.size());
  for (TumWriter* t : {odometry.get(), mapped.get(), poses.get()}) t->finish();
  poses_covariance->finish();
  js.finish();
  // Everything is on disk: only now is an earlier run's output replaced.
  for (TumWriter* t : {odometry.get(), mapped.get(), poses.get()}) t->commit();
  poses_covariance->commit();
  if (std::filesystem::exists(map_staging())) {
    commit_staged(map_staging(), dir / "map.pcd");
  } else {
    std::filesystem::remove(dir / "map.pcd");  // this run built no map (mapping.enabled false)
  }
  js.commit();
}

void add_source_counters(RunStats& s, const std::string& prefix, const io::SourceStats& st) {
  s.set_counter(prefix + ".records", st.records);
  s.set_counter(prefix + ".filtered", st.filtered);
  s.set_counter(prefix + ".oversize", st.oversize);
  s.set_counter(prefix + ".truncated", st.truncated);
  s.set_counter(prefix + ".fragments", st.fragments);
  s.set_counter(prefix + ".malformed", st.malformed);
  s.set_counter(prefix + ".errors", st.errors);
  s.set_counter(prefix + ".disconnects", st.disconnects);
  s.set_counter(prefix + ".reconnects", st.reconnects);
}

void SourceCounterLog::maybe_log(const io::SourceStats& st,
                                 std::chrono::steady_clock::time_point now) {
  // A device lost or back is logged at once (its rate is bounded by the serial source's reopen
  // interval); drop counters at most once per period.
  const bool link = st.disconnects != last_.disconnects || st.reconnects != last_.reconnects;
  if (now < next_ && !link) return;
  const bool changed = link || st.filtered != last_.filtered || st.oversize != last_.oversize ||
                       st.truncated != last_.truncated || st.fragments != last_.fragments ||
                       st.malformed != last_.malformed || st.errors != last_.errors;
  if (!changed) return;
  next_ = now + period_;
  spdlog::warn(
      "source {}: filtered {} (+{}), oversize {} (+{}), truncated {}, fragments {}, malformed {}, "
      "errors {} (+{}), disconnects {}, reconnects {} (+{})",
      what_, st.filtered, st.filtered - last_.filtered, st.oversize, st.oversize - last_.oversize,
      st.truncated, st.fragments, st.malformed, st.errors, st.errors - last_.errors, st.disconnects,
      st.reconnects, st.reconnects - last_.reconnects);
  last_ = st;
}

void add_output_counters(RunStats& s, const OutputStage& output) {
  s.set_counter("output.published", output.published());
  s.set_counter("output.estimates_too_old", output.estimates_too_old());
  s.set_counter("output.rejected_samples", output.predictor().rejected_samples());
  s.set_counter("output.rejected_estimates", output.predictor().rejected_estimates());
  s.set_counter("output.nonfinite_poses", output.predictor().nonfinite_outputs());
  const PoseStatusCounts& c = output.status_counts();
  s.set_counter("poses.initializing", c.of(PoseStatus::kInitializing));
  s.set_counter("poses.tracking", c.of(PoseStatus::kTracking));
  s.set_counter("poses.degraded", c.of(PoseStatus::kDegraded));
  s.set_counter("poses.imu_only", c.of(PoseStatus::kImuOnly));
  s.set_counter("poses.reset", c.of(PoseStatus::kReset));
  s.set_counter("poses.imu_only_recoveries", c.imu_only_recoveries);
}

void add_frontend_counters(RunStats& s, const LidarFrontEnd& lidar, const ImuFrontEnd& imu) {
  const auto& l = lidar.stats();
  s.set_counter("lidar.datagrams", l.datagrams);
  s.set_counter("lidar.decoded", l.decoded);
  s.set_counter("lidar.decode_errors", l.decode_errors);
  s.set_counter("lidar.aux_packets", l.aux_packets);
  s.set_counter("lidar.aux_errors", l.aux_errors);
  s.set_counter("lidar.rejected_points", l.rejected_points);
  s.set_counter("lidar.flagged_scans", l.flagged_scans);
  const auto& g = lidar.integrity();
  s.set_counter("lidar.rejected_rate", g.rejected_rate);
  s.set_counter("lidar.rejected_interleaved", g.rejected_interleaved);
  s.set_counter("lidar.rejected_backwards", g.rejected_backwards);
  s.set_counter("lidar.stream_switches", g.switches);
  s.set_counter("lidar.invalid_stamps", l.invalid_stamps);
  const auto& a = lidar.assembler();
  s.set_counter("assembler.scans", a.scans);
  s.set_counter("assembler.missing_packets", a.missing_packets);
  s.set_counter("assembler.dropped_scans", a.dropped_scans);
  s.set_counter("assembler.overflowed_points", a.overflowed_points);
  s.set_counter("assembler.late_packets", a.late_packets);
  s.set_counter("assembler.duplicate_packets", a.duplicate_packets);
  s.set_counter("assembler.reordered_packets", a.reordered_packets);
  s.set_counter("assembler.time_steps", a.time_steps);
  s.set_counter("assembler.forced_cuts", a.forced_cuts);
  s.set_counter("assembler.late_points", a.late_points);
  s.set_counter("lidar_clock.unlocked_packets", lidar.clock().unlocked_packets);
  s.set_counter("lidar_clock.receive_steps", lidar.clock().receive_steps);
  s.set_counter("lidar_clock.rollovers", lidar.clock().rollovers);
  s.set_counter("lidar_clock.hour_corrections", lidar.clock().hour_corrections);
  s.set_counter("lidar_clock.reordered", lidar.clock().reordered);
  s.set_counter("lidar_clock.lock_changes", lidar.clock().lock_changes);
  s.set_counter("lidar_clock.clock_steps", lidar.clock().clock_steps);
  s.set_counter("imu_clock.receive_steps", imu.clock().receive_steps);
  const auto& i = imu.stats();
  s.set_counter("imu.samples", i.samples);
  s.set_counter("imu.decode_errors", i.decode_errors);
  s.set_counter("imu.untimed", i.untimed);
  s.set_counter("imu.no_inertial_data", imu.extractor().without_imu);
  s.set_counter("imu.rejected_nonfinite", i.rejected_nonfinite);
  s.set_counter("imu.rejected_out_of_range", i.rejected_out_of_range);
  s.set_counter("imu.lost_messages", imu.extractor().lost_messages);
  s.set_counter("imu.counter_repeats", imu.extractor().counter_repeats);
  s.set_counter("xbus.bad_checksums", imu.framer().bad_checksums);
  s.set_counter("xbus.resyncs", imu.framer().resyncs);
  s.set_counter("xbus.garbage_bytes", imu.framer().garbage_bytes);
}

void add_chain_counters(RunStats& s, const EstimationChain& chain) {
  const auto& c = chain.lio().counters();
  s.set_counter("estimator.scans", c.scans);
  s.set_counter("estimator.imu_samples", c.imu_samples);
  s.set_counter("estimator.imu_overflow", c.imu_overflow);
  s.set_counter("estimator.imu_out_of_order", c.imu_out_of_order);
  s.set_counter("estimator.imu_gaps", c.imu_gaps);
  s.set_counter("estimator.degenerate_scans", c.degenerate_scans);
  s.set_counter("estimator.insufficient_scans", c.insufficient_scans);
  s.set_counter("estimator.resets", c.resets);
  s.set_counter("estimator.rejected_scans", c.rejected_scans);
  s.set_counter("estimator.inconsistent_scans", c.inconsistent_scans);
  s.set_counter("estimator.inconsistency_resets", c.inconsistency_resets);
  s.set_counter("estimator.nonfinite_resets", c.nonfinite_resets);
  s.set_counter("estimator.imu_nonfinite", c.imu_nonfinite);
  s.set_counter("estimator.unverified_scans", c.unverified_scans);
  s.set_counter("estimator.flagged_scans", c.flagged_scans);
  s.set_mapping_enabled(chain.mapping_enabled());
  if (!chain.mapping_enabled()) return;
  s.set_counter("mapping.keyframes", chain.mapper().keyframes());
  s.set_counter("mapping.loop_closures", chain.mapper().loop_closures());
}

}  // namespace lins::app
