#include "tools/lins-sim/faults.hpp"

#include <algorithm>
#include <stdexcept>

namespace lins::sim {
namespace {

std::set<std::uint64_t> choose(SimRng& rng, std::uint64_t count, std::uint64_t population) {
  std::set<std::uint64_t> out;
  count = std::min(count, population);
  while (out.size() < count) out.insert(rng.below(population));
  return out;
}

}  // namespace

TimeInterval parse_interval(const std::string& text) {
  const auto colon = text.find(':');
  try {
    if (colon == std::string::npos) throw std::invalid_argument("");
    TimeInterval iv{std::stod(text.substr(0, colon)), std::stod(text.substr(colon + 1))};
    if (iv.duration_s <= 0.0 || iv.start_s < 0.0) throw std::invalid_argument("");
    return iv;
  } catch (const std::exception&) {
    throw std::invalid_argument("bad interval '" + text + "' (want START:DURATION seconds)");
  }
}

FaultPlan::FaultPlan(const FaultOptions& options, std::uint64_t seed, std::uint64_t lidar_packets,
                     std::uint64_t imu_samples)
    : options_(options), seed_(seed) {
  SimRng rng(seed, RngStream::kFaults);
  if (lidar_packets > 0) lidar_targets_ = choose(rng, options.corrupt_lidar_packets, lidar_packets);
  if (imu_samples > 0) imu_targets_ = choose(rng, options.corrupt_imu_frames, imu_samples);
}

bool FaultPlan::lose_packet(std::uint64_t index) const noexcept {
  if (options_.packet_loss <= 0.0) return false;
  SimRng rng(mix_seed(seed_, index), RngStream::kFaults);
  return rng.uniform() < options_.packet_loss;
}

bool FaultPlan::in_lidar_blackout(double t) const noexcept {
  return std::any_of(options_.lidar_blackouts.begin(), options_.lidar_blackouts.end(),
                     [t](const TimeInterval& iv) { return iv.contains(t); });
}

bool FaultPlan::in_imu_gap(double t) const noexcept {
  return std::any_of(options_.imu_gaps.begin(), options_.imu_gaps.end(),
                     [t](const TimeInterval& iv) { return iv.contains(t); });
}

bool FaultPlan::corrupt(const std::set<std::uint64_t>& chosen, std::uint64_t stream,
                        std::uint64_t index, std::uint8_t* data, std::size_t size,
                        CorruptedByte& out) const noexcept {
  if (size == 0 || chosen.count(index) == 0) return false;
  SimRng rng(mix_seed(seed_ ^ stream, index), RngStream::kFaults);
  out.index = index;
  out.offset = static_cast<std::uint32_t>(rng.below(size));
  out.before = data[out.offset];
  out.after = static_cast<std::uint8_t>(out.before ^ (1U + rng.below(255)));
  data[out.offset] = out.after;
  return true;
}

bool FaultPlan::corrupt_lidar(std::uint64_t index, std::uint8_t* data, std::size_t size,
                              CorruptedByte& out) const noexcept {
  return corrupt(lidar_targets_, 0x11, index, data, size, out);
}

bool FaultPlan::corrupt_imu(std::uint64_t index, std::uint8_t* data, std::size_t size,
                            CorruptedByte& out) const noexcept {
  return corrupt(imu_targets_, 0x22, index, data, size, out);
}

}  // namespace lins::sim
