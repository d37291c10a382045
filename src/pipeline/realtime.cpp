#include "lins/pipeline/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace lins::pipeline {

void apply_thread_realtime(const char* thread_name, const ThreadRealtime& rt, RealtimeResult& out) {
  pthread_setname_np(pthread_self(), thread_name);
  if (rt.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<unsigned>(rt.cpu), &set);
    if (const int rc = pthread_setaffinity_np(pthread_self(), sizeof set, &set); rc != 0) {
      out.warnings.push_back(std::string(thread_name) + ": cannot pin to CPU " +
                             std::to_string(rt.cpu) + ": " + std::strerror(rc));
    }
  }
  if (rt.priority > 0) {
    sched_param p{};
    p.sched_priority = rt.priority;
    if (const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p); rc != 0) {
      out.warnings.push_back(std::string(thread_name) + ": SCHED_FIFO priority " +
                             std::to_string(rt.priority) + " not permitted (" + std::strerror(rc) +
                             "; needs CAP_SYS_NICE or RLIMIT_RTPRIO): running at normal priority");
    }
  }
}

void apply_memory_lock(bool lock, RealtimeResult& out) {
  if (!lock) return;
  if (::mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    out.warnings.push_back(std::string("mlockall failed (") + std::strerror(errno) +
                           "; raise LimitMEMLOCK): memory may be paged");
  }
}

void parse_thread_settings(const std::string& text, RealtimeConfig& config) {
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("bad thread setting '" + item + "'");
    const std::string name = item.substr(0, eq);
    const std::string value = item.substr(eq + 1);
    ThreadRealtime* t = name == "lidar_rx"    ? &config.lidar_rx
                        : name == "imu_rx"    ? &config.imu_rx
                        : name == "estimator" ? &config.estimator
                        : name == "mapping"   ? &config.mapping
                        : name == "output"    ? &config.output
                                              : nullptr;
    if (t == nullptr) throw std::invalid_argument("unknown thread '" + name + "'");
    const auto colon = value.find(':');
    try {
      t->cpu = std::stoi(value.substr(0, colon));
      if (colon != std::string::npos) t->priority = std::stoi(value.substr(colon + 1));
    } catch (const std::exception&) {
      throw std::invalid_argument("bad thread setting '" + item + "': expected name=cpu[:prio]");
    }
    if (t->priority < 0 || t->priority > 99) {
      throw std::invalid_argument("bad thread setting '" + item + "': priority must be 0..99");
    }
  }
}

}  // namespace lins::pipeline

namespace lins::pipeline {

RealtimeConfig merge_realtime(const RealtimeConfig& file, const RealtimeConfig& command_line) {
  RealtimeConfig out = file;
  out.mlockall = file.mlockall || command_line.mlockall;
  const ThreadRealtime unset{};
  const auto pick = [&unset](ThreadRealtime& o, const ThreadRealtime& cli) {
    if (!(cli == unset)) o = cli;
  };
  pick(out.lidar_rx, command_line.lidar_rx);
  pick(out.imu_rx, command_line.imu_rx);
  pick(out.estimator, command_line.estimator);
  pick(out.mapping, command_line.mapping);
  pick(out.output, command_line.output);
  return out;
}

}  // namespace lins::pipeline
