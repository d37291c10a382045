// lins-eval --gt GT.tum --est EST.tum [--json OUT.json] [--plot OUT.png]
// Scores an estimated trajectory against ground truth (see metrics.hpp). Exit codes: 0 ok,
// 1 usage or unreadable input, 2 empty or non-overlapping trajectories, 3 plotting failed.
#include <boost/program_options.hpp>
#include <cstdlib>
#include <iostream>
#include <string>

#include "lins/trajectory/tum.hpp"
#include "tools/lins-eval/metrics.hpp"
#include "tools/lins-eval/report.hpp"

namespace po = boost::program_options;

namespace {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

int run_plot(const std::string& gt, const std::string& est, const std::string& png) {
  const char* env = std::getenv("LINS_PLOT_SCRIPT");
  const std::string script = env != nullptr ? env : LINS_PLOT_SCRIPT;
  // Debian's interpreter has python3-matplotlib; fall back to whatever python3 is on PATH.
  const std::string python =
      std::system("test -x /usr/bin/python3") == 0 ? "/usr/bin/python3" : "python3";
  const std::string cmd = python + " " + shell_quote(script) + " --gt " + shell_quote(gt) +
                          " --traj " + shell_quote(est) + " --out " + shell_quote(png);
  return std::system(cmd.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description opts("lins-eval options");
  opts.add_options()("help,h", "show this help")("gt", po::value<std::string>()->required(),
                                                 "ground truth TUM file")(
      "est", po::value<std::string>()->required(), "estimated TUM file")(
      "json", po::value<std::string>(), "write the metrics as JSON here")(
      "plot", po::value<std::string>(), "draw trajectories and errors into this PNG")(
      "max-gap", po::value<double>()->default_value(0.5),
      "max distance in seconds from an estimate to the GT samples around it");
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, opts), vm);
    if (vm.count("help") != 0U) {
      std::cout << opts << '\n';
      return 0;
    }
    po::notify(vm);
  } catch (const std::exception& e) {
    std::cerr << "lins-eval: " << e.what() << '\n' << opts << '\n';
    return 1;
  }
  try {
    const auto gt = lins::trajectory::read_tum(vm["gt"].as<std::string>());
    const auto est = lins::trajectory::read_tum(vm["est"].as<std::string>());
    if (gt.empty() || est.empty()) {
      std::cerr << "lins-eval: " << (gt.empty() ? "ground truth" : "estimate") << " is empty\n";
      return 2;
    }
    const auto pairs =
        lins::eval::associate(gt, est, lins::from_seconds(vm["max-gap"].as<double>()));
    if (pairs.size() < 2) {
      std::cerr << "lins-eval: the trajectories do not overlap in time (" << pairs.size()
                << " associated poses)\n";
      return 2;
    }
    const auto result = lins::eval::evaluate(pairs);
    lins::eval::print_report(std::cout, result);
    if (vm.count("json") != 0U) lins::eval::write_json(vm["json"].as<std::string>(), result);
    if (vm.count("plot") != 0U && run_plot(vm["gt"].as<std::string>(), vm["est"].as<std::string>(),
                                           vm["plot"].as<std::string>()) != 0) {
      std::cerr << "lins-eval: plotting failed\n";
      return 3;
    }
  } catch (const std::exception& e) {
    std::cerr << "lins-eval: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
