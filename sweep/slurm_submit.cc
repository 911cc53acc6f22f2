#include "sweep/slurm_submit.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <system_error>

#include "child_process/tied_child.h"

namespace testbed::sweep {

namespace {

// Reads `fd` to its end or the deadline; false at the deadline.
bool read_until_end(int fd, std::chrono::steady_clock::time_point deadline, std::string& out) {
  char buf[512];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) return ready == 0 ? false : true;
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;  // the end (every writer closed), or an error: nothing more
    // sbatch prints a line; a flood is cut rather than held whole.
    if (out.size() < 64 * 1024) out.append(buf, static_cast<std::size_t>(n));
  }
}

}  // namespace

SubmitResult submit_batch_script(const std::filesystem::path& script_file, double timeout_s,
                                 const std::string& sbatch) {
  SubmitResult result;
  const std::string program = child_process::find_on_path(sbatch);
  if (program.empty()) {
    result.error = fmt::format("{} is not on PATH (is Slurm installed?)", sbatch);
    return result;
  }
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) {
    result.error = fmt::format("cannot start {}: {}", sbatch, std::strerror(errno));
    return result;
  }
  child_process::TiedChildSpec spec;
  spec.argv = {program, "--parsable", script_file.string()};
  spec.stdout_fd = pipe_fds[1];
  spec.stderr_fd = pipe_fds[1];
  spec.parent_death_signal = SIGKILL;  // a submit has nothing to save
  pid_t pid = 0;
  try {
    pid = child_process::spawn_tied_child(spec);
  } catch (const std::system_error& e) {
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    result.error = e.what();
    return result;
  }
  ::close(pipe_fds[1]);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(timeout_s));
  const bool ended = read_until_end(pipe_fds[0], deadline, result.output);
  ::close(pipe_fds[0]);
  if (!ended) child_process::signal_child_group(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  while (!result.output.empty() && (result.output.back() == '\n' || result.output.back() == '\r')) {
    result.output.pop_back();
  }
  if (!ended) {
    result.error = fmt::format("{} did not answer within {} s", sbatch, timeout_s);
  } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    result.error =
        result.output.empty() ? fmt::format("{} failed with no message", sbatch) : result.output;
  } else {
    result.submitted = true;
    result.job_id = result.output.substr(0, result.output.find(';'));
  }
  return result;
}

}  // namespace testbed::sweep
