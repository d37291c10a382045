#include "tests/reliability/fake_imu.hpp"

#include <fcntl.h>
#include <pty.h>
#include <unistd.h>

#include <array>
#include <thread>

#include "drivers/xsens/xbus_constants.hpp"
#include "drivers/xsens/xbus_writer.hpp"
#include "drivers/xsens/xsens_device_configurator.hpp"
#include "tools/lins-sim/mti_emulator.hpp"

namespace lins::reliability {

using Clock = std::chrono::steady_clock;

void FakeImu::stream(Clock::duration d) {
  using namespace std::chrono_literals;
  const auto end = Clock::now() + d;
  auto next = Clock::now();
  std::array<std::uint8_t, 256> frame{};
  while (Clock::now() < end) {
    xsens::MtData2Builder b;
    (void)b.add_u16(xsens::xdi::kPacketCounter, counter_++);
    (void)b.add_u32(xsens::xdi::kSampleTimeFine, fine_);
    (void)b.add_vec3(xsens::xdi::kAcceleration, 0.0, 0.0, 9.81);
    (void)b.add_vec3(xsens::xdi::kRateOfTurn, 0.0, 0.0, 0.0);
    fine_ += 100;  // 10 kHz ticks: 10 ms
    const std::size_t n = b.write_frame(MutableByteSpan(frame));
    if (n > 0 && master_ >= 0) (void)!::write(master_, frame.data(), n);
    next += 10ms;
    std::this_thread::sleep_until(next);
  }
}

std::uint64_t FakeImu::acknowledge_only(Clock::duration d) {
  using namespace std::chrono_literals;
  sim::MtiEmulator device(xsens::default_imu_outputs(400));
  const int flags = ::fcntl(master_, F_GETFL);
  (void)::fcntl(master_, F_SETFL, flags | O_NONBLOCK);
  std::array<std::uint8_t, 512> host{};
  const auto end = Clock::now() + d;
  while (Clock::now() < end) {
    const ssize_t n = ::read(master_, host.data(), host.size());
    if (n > 0) {
      device.on_host_bytes(ByteSpan(host.data(), static_cast<std::size_t>(n)));
      const ByteSpan reply = device.take_output();
      if (!reply.empty()) (void)!::write(master_, reply.data(), reply.size());
    } else {
      std::this_thread::sleep_for(5ms);
    }
  }
  (void)::fcntl(master_, F_SETFL, flags);
  return device.stats().commands;
}

void FakeImu::unplug() {
  if (master_ >= 0) ::close(master_);
  if (slave_ >= 0) ::close(slave_);
  master_ = slave_ = -1;
  path_.clear();
}

bool FakeImu::plug() {
  std::array<char, 256> name{};
  if (master_ >= 0 || ::openpty(&master_, &slave_, name.data(), nullptr, nullptr) != 0) {
    return master_ >= 0;
  }
  // Not inherited by the daemon started later: its copy of the master would keep the
  // device alive after unplug().
  (void)::fcntl(master_, F_SETFD, FD_CLOEXEC);
  (void)::fcntl(slave_, F_SETFD, FD_CLOEXEC);
  path_ = name.data();
  return true;
}

}  // namespace lins::reliability
