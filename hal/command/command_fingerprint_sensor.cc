#include "hal/command/command_fingerprint_sensor.h"

#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <thread>

#include "child_process/tied_child.h"

namespace testbed::hal::command {

bool read_pgm(const std::string& path, FingerprintImage& image, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = fmt::format("cannot open {}", path);
    return false;
  }
  std::string magic;
  int width = 0, height = 0, maxval = 0;
  in >> magic;
  // Comments (# ...) may sit between the header's numbers.
  const auto number = [&in](int& v) {
    in >> std::ws;
    while (in.peek() == '#') {
      std::string line;
      std::getline(in, line);
      in >> std::ws;
    }
    in >> v;
  };
  number(width);
  number(height);
  number(maxval);
  if (magic != "P5" || !in || width <= 0 || height <= 0 || maxval <= 0 || maxval > 255) {
    error = fmt::format("{} is not an 8-bit binary PGM (P5)", path);
    return false;
  }
  in.get();  // the one whitespace after maxval
  image.width_px = width;
  image.height_px = height;
  image.grey.assign(static_cast<size_t>(width) * static_cast<size_t>(height), 0);
  in.read(reinterpret_cast<char*>(image.grey.data()),
          static_cast<std::streamsize>(image.grey.size()));
  if (in.gcount() != static_cast<std::streamsize>(image.grey.size())) {
    error = fmt::format("{}: {} of {} pixels", path, in.gcount(), image.grey.size());
    return false;
  }
  return true;
}

CommandFingerprintSensor::CommandFingerprintSensor(std::string name,
                                                   CommandFingerprintConfig config)
    : FingerprintSensor(std::move(name)), config_(std::move(config)) {}

Result CommandFingerprintSensor::on_configure() {
  if (config_.program.empty()) {
    return Result::error(ErrorKind::fault, name() +
                                               ": no capture program (devices.fingerprint."
                                               "command.program)");
  }
  return Result::ok();
}

Result CommandFingerprintSensor::finger_present(const std::string&, bool& present) {
  if (Result r = refuse_unless_active("finger_present"); !r) return r;
  present = true;
  return Result::ok();
}

Result CommandFingerprintSensor::capture(const std::string& sensor_id, FingerprintImage& image) {
  if (Result r = refuse_unless_active("capture"); !r) return r;
  const std::string out =
      (std::filesystem::path(config_.work_dir) /
       fmt::format("capture_{}_{}.pgm", static_cast<long>(getpid()), ++captures_))
          .string();
  std::vector<std::string> argv{config_.program};
  argv.insert(argv.end(), config_.args.begin(), config_.args.end());
  argv.insert(argv.end(), {"--sensor", sensor_id, "--out", out});
  const std::string command = fmt::format("{}", fmt::join(argv, " "));
  // A tied child in its own group: it dies with the run (a capture tool has nothing to save),
  // and a tool that hangs is killed with whatever it started.
  child_process::TiedChildSpec spec;
  spec.argv = argv;
  spec.argv[0] = child_process::find_on_path(config_.program);
  spec.parent_death_signal = SIGKILL;
  pid_t pid = 0;
  try {
    if (spec.argv[0].empty()) throw std::system_error(ENOENT, std::generic_category());
    pid = child_process::spawn_tied_child(spec);
  } catch (const std::system_error& e) {
    return Result::error(ErrorKind::fault, fmt::format("{}: cannot run '{}': {}", name(), command,
                                                       e.code().message()));
  }
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(config_.timeout_s);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      child_process::signal_child_group(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return Result::error(ErrorKind::fault, fmt::format("{}: '{}' did not finish within {} s",
                                                         name(), command, config_.timeout_s));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return Result::error(ErrorKind::fault,
                         fmt::format("{}: '{}' failed (exit status {})", name(), command,
                                     WIFEXITED(status) ? WEXITSTATUS(status) : -1));
  }
  std::string error;
  const bool read = read_pgm(out, image, error);
  std::error_code ec;
  std::filesystem::remove(out, ec);
  if (!read) return Result::error(ErrorKind::fault, fmt::format("{}: {}", name(), error));
  return Result::ok();
}

}  // namespace testbed::hal::command
