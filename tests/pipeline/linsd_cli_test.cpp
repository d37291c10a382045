// linsd's command line: --check-config exit codes and messages, usage errors.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace {

struct Result {
  int code = -1;
  std::string output;
};

Result run_linsd(const std::string& args) {
  Result r;
  const std::string cmd = std::string("'") + LINSD_EXE + "' " + args + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) r.output += buf;
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string data(const char* name) {
  return std::string(LINS_PIPELINE_TEST_DATA) + "/" + name;
}

TEST(LinsdCli, CheckConfigPrintsTheEffectiveConfiguration) {
  const Result r = run_linsd("--check-config " + data("good_mavlink.yaml"));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("vlp16_hires"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("239.255.10.1:14550"), std::string::npos);
  EXPECT_NE(r.output.find("mavlink"), std::string::npos);
  EXPECT_NE(r.output.find("max_range"), std::string::npos) << "defaults are printed too";
}

TEST(LinsdCli, CheckConfigAppliesOverrides) {
  const Result r =
      run_linsd("--check-config " + data("good_mavlink.yaml") + " --set lidar.port=2370");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("2370"), std::string::npos) << r.output;
}

TEST(LinsdCli, CheckConfigRejectsAnUnknownKeyNamingFileKeyAndLine) {
  const Result r = run_linsd("--check-config " + data("bad_unknown_key.yaml"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("bad_unknown_key.yaml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("prot"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(":3"), std::string::npos) << "line of the key: " << r.output;
}

TEST(LinsdCli, CheckConfigRejectsBadOutputSettings) {
  Result r = run_linsd("--check-config " + data("bad_output_format.yaml"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("format"), std::string::npos) << r.output;
  r = run_linsd("--check-config " + data("bad_destination.yaml"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("destination"), std::string::npos) << r.output;
}

TEST(LinsdCli, CheckConfigOnAMissingFileFails) {
  const Result r = run_linsd("--check-config " + data("does_not_exist.yaml"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("does_not_exist.yaml"), std::string::npos) << r.output;
}

TEST(LinsdCli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run_linsd("replay -c " + data("good_mavlink.yaml")).code, 2) << "--lidar missing";
  EXPECT_EQ(run_linsd("fly").code, 2);
  EXPECT_EQ(run_linsd("replay -c x.yaml --lidar a --imu b --out c --speed fast").code, 2);
  const Result help = run_linsd("--help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.output.find("linsd replay"), std::string::npos);
}

}  // namespace
