// The lins-eval program: exit status on good, empty, non-overlapping and malformed input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("lins_eval_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

void write_line_traj(const fs::path& p, double t0, int n) {
  std::ofstream out(p);
  for (int i = 0; i < n; ++i) out << t0 + 0.1 * i << " " << i * 0.5 << " 0 0 0 0 0 1\n";
}

int run(const std::string& args) {
  const std::string cmd = std::string(LINS_EVAL_EXE) + " " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(EvalCli, ExitCodes) {
  const fs::path d = temp_dir();
  write_line_traj(d / "gt.tum", 1000.0, 200);
  write_line_traj(d / "late.tum", 5000.0, 200);
  std::ofstream(d / "empty.tum") << "# nothing\n";
  std::ofstream(d / "bad.tum") << "1000.0 1 2 3\n";
  const std::string gt = (d / "gt.tum").string();
  EXPECT_EQ(run("--gt " + gt + " --est " + gt + " --json " + (d / "r.json").string()), 0);
  EXPECT_TRUE(fs::exists(d / "r.json"));
  EXPECT_EQ(run("--gt " + gt + " --est " + (d / "late.tum").string()), 2);
  EXPECT_EQ(run("--gt " + gt + " --est " + (d / "empty.tum").string()), 2);
  EXPECT_EQ(run("--gt " + gt + " --est " + (d / "bad.tum").string()), 1);
  EXPECT_EQ(run("--gt " + gt + " --est " + (d / "missing.tum").string()), 1);
  EXPECT_NE(run("--gt " + gt), 0);
  fs::remove_all(d);
}

}  // namespace
