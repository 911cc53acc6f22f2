#pragma once
// Runs the testbed binary and reads what it wrote.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace testbed::app_test {

struct RunResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// Runs a shell command line, stdout and stderr together.
inline RunResult run_testbed_command(const std::string& command_line) {
  const std::string cmd = command_line + " 2>&1";
  RunResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) r.output.append(buf, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline RunResult run_testbed(const std::string& args) {
  return run_testbed_command(std::string(TESTBED_BINARY) + " " + args);
}

// The same, with `dir` as the working folder.
inline RunResult run_testbed_in(const std::filesystem::path& dir, const std::string& args) {
  return run_testbed_command("cd '" + dir.string() + "' && " + TESTBED_BINARY + " " + args);
}

inline std::string scenario(const std::string& name) {
  return std::string(TESTBED_SOURCE_DIR) + "/scenarios/" + name;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline nlohmann::json read_json(const std::filesystem::path& p) {
  return nlohmann::json::parse(read_file(p));
}

// A fresh, empty folder for one test's outputs.
inline std::filesystem::path out_dir(const std::string& test_name) {
  const auto dir = std::filesystem::temp_directory_path() / ("testbed_app_test_" + test_name);
  std::filesystem::remove_all(dir);
  return dir;
}

inline std::filesystem::path write_scenario(const std::string& test_name, const std::string& yaml) {
  const auto file =
      std::filesystem::temp_directory_path() / ("testbed_app_test_" + test_name + ".yaml");
  std::ofstream(file) << yaml;
  return file;
}

}  // namespace testbed::app_test
