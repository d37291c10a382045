// lins-decode: prints decoded lidar points (per packet or per assembled scan) from a pcap, or
// decoded IMU samples from a serial log (.mtb raw Xbus or .xlog, told apart by the magic).
//   lins-decode CAPTURE.pcap [--csv] [--scans] [-c CONFIG] [--set key=value]...
//   lins-decode --imu LOG.mtb|LOG.xlog [--csv]
// Data goes to stdout, the summary to stderr.
#include <boost/program_options.hpp>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "imu_decode.hpp"
#include "lidar_decode.hpp"
#include "lins/core/config_loader.hpp"

namespace po = boost::program_options;

namespace {

// lidar.sensor_address is applied only when the user gave it (captures are often recorded
// from another address than the default).
bool sensor_address_given(const std::string& config_path, const std::vector<std::string>& sets) {
  for (const auto& s : sets) {
    if (s.rfind("lidar.sensor_address=", 0) == 0) return true;
  }
  if (config_path.empty()) return false;
  std::ifstream in(config_path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.find("sensor_address") != std::string::npos;
}

int run(int argc, char** argv) {
  std::string capture;
  std::string imu_log;
  std::string config_path;
  std::vector<std::string> sets;
  po::options_description opts("lins-decode options");
  opts.add_options()("help,h", "show this help")(
      "csv",
      "CSV on stdout: a header line, then one row per point (lidar) or MTData2 message (imu)")(
      "scans", "assemble revolutions (ScanAssembler) and print per scan instead of per packet")(
      "no-points", "print only one line per packet / scan (and the summary), no points")(
      "imu", po::value(&imu_log), "decode an IMU serial log (.mtb raw Xbus or .xlog) instead")(
      "config,c", po::value(&config_path), "configuration file (default: built-in defaults)")(
      "set", po::value(&sets)->composing(),
      "override a configuration key: --set key=value (repeatable)")(
      "capture", po::value(&capture), "the pcap capture (positional)");
  po::positional_options_description pos;
  pos.add("capture", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(argc, argv).options(opts).positional(pos).run(), vm);
  po::notify(vm);
  if (vm.count("help") != 0 || (capture.empty() && imu_log.empty())) {
    std::cout << "usage: lins-decode CAPTURE.pcap [--csv] [--scans] [--no-points] [-c CONFIG] "
                 "[--set k=v]...\n"
                 "       lins-decode --imu LOG.mtb|LOG.xlog [--csv]\n"
              << opts;
    return vm.count("help") != 0 ? 0 : 2;
  }
  const lins::Config config =
      config_path.empty() ? lins::default_config(sets) : lins::load_config(config_path, sets);
  std::ios::sync_with_stdio(false);
  if (!imu_log.empty())
    return lins::tools::decode_imu_log(imu_log, vm.count("csv") != 0, std::cout, std::cerr);
  lins::tools::LidarDecodeOptions o;
  o.csv = vm.count("csv") != 0;
  o.scans = vm.count("scans") != 0;
  o.points = vm.count("no-points") == 0;
  o.filter_source = sensor_address_given(config_path, sets);
  return lins::tools::decode_lidar_capture(capture, config, o, std::cout, std::cerr);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "lins-decode: " << e.what() << "\n";
    return 2;
  }
}
