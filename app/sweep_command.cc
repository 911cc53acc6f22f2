#include "app/sweep_command.h"

#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <optional>
#include <thread>

#include "app/run_command.h"
#include "runner/prepared_run.h"
#include "sweep/collector.h"
#include "sweep/local_runner.h"
#include "sweep/run_record.h"
#include "sweep/slurm_submit.h"
#include "sweep/sweep_plan.h"
#include "sweep/validation_progress.h"

namespace testbed::app {

namespace fs = std::filesystem;

namespace {

struct LoadedSweep {
  sweep::SweepFile file;
  std::vector<sweep::SweepRun> runs;
  fs::path out_dir;
};

LoadedSweep load_sweep(const SweepRequest& request) {
  LoadedSweep s{sweep::parse_sweep_file(request.sweep_file), {}, {}};
  s.runs = sweep::expand_plan(s.file);
  s.out_dir = request.out_dir.empty() ? s.file.out_dir : fs::absolute(request.out_dir);
  return s;
}

// A run's scenario checked as `testbed validate` does. An error caused by a swept or fixed
// key is reported at that key's line in the sweep file, naming the run.
void validate_run(const LoadedSweep& s, const sweep::SweepRun& run) {
  try {
    runner::prepare_run(s.file.base, run.overrides(s.file), /*render=*/false);
  } catch (const scenario::ScenarioError& e) {
    std::vector<std::string> keys = s.file.swept_keys();
    for (const std::string& o : s.file.fixed) keys.push_back(o.substr(0, o.find('=')));
    const auto at_key = [&](const std::string& k) {
      return scenario::ScenarioError(
          s.file.where(k), k, fmt::format("run {:04d} ({}): {}", run.index, run.label(), e.what()));
    };
    for (const std::string& k : keys) {
      if (e.key_path() == k || e.key_path().rfind(k + ".", 0) == 0) throw at_key(k);
    }
    // A check between fields (a step above the force limit) names the other field first; the
    // swept key it mentions is the one the sweep changed.
    for (const std::string& k : keys) {
      if (std::string(e.what()).find(k) != std::string::npos) throw at_key(k);
    }
    throw scenario::ScenarioError(s.file.file.string(), "base",
                                  fmt::format("run {:04d}: {}", run.index, e.what()));
  }
}

void validate_all(const LoadedSweep& s) {
  sweep::ValidationProgress progress(static_cast<int>(s.runs.size()));
  int checked = 0;
  for (const sweep::SweepRun& run : s.runs) {
    validate_run(s, run);
    progress.checked(++checked);
  }
}

fs::path testbed_binary() { return fs::read_symlink("/proc/self/exe"); }

sweep::RunJob make_job(const LoadedSweep& s, const sweep::SweepRun& run, const fs::path& exe) {
  sweep::RunJob job;
  job.index = run.index;
  job.dir = sweep::run_dir(s.out_dir, run.index);
  job.label = run.label();
  job.argv = {exe.string(), "run", s.file.base.string()};
  for (const std::string& o : run.overrides(s.file)) {
    job.argv.push_back("--set");
    job.argv.push_back(o);
  }
  job.argv.insert(job.argv.end(), {"--out", job.dir.string(), "--no-render"});
  return job;
}

int bad_input(const std::exception& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return kExitBadInput;
}

// The sweep with every run checked, or nullopt after printing the error.
std::optional<LoadedSweep> load_and_validate(const SweepRequest& request) {
  try {
    LoadedSweep s = load_sweep(request);
    validate_all(s);
    return s;
  } catch (const scenario::ScenarioError& e) {
    bad_input(e);
    return std::nullopt;
  }
}

// The runs, or nullopt after printing why the output folder could not be written
// (permissions, a full disk).
std::optional<sweep::LocalRunSummary> run_jobs(const std::vector<sweep::RunJob>& jobs,
                                               const sweep::LocalRunOptions& options) {
  try {
    return sweep::run_locally(jobs, options);
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return std::nullopt;
  }
}

void print_summary(const sweep::LocalRunSummary& sum) {
  fmt::print("sweep: {} runs: {} finished now, {} already, {} failed{} in {:.1f} s wall\n",
             sum.total, sum.finished, sum.skipped, sum.failed.size(),
             sum.interrupted ? ", interrupted" : "", sum.wall_s);
  for (int i : sum.failed) fmt::print("  failed: run {:04d}\n", i);
  for (int i : sum.held) {
    fmt::print("  not started: run {:04d} (its folder is held by another live process)\n", i);
  }
}

}  // namespace

int sweep_plan_command(const SweepRequest& request) {
  try {
    const LoadedSweep s = load_sweep(request);
    fmt::print("{}: base {}, {} runs into {}\n", request.sweep_file.string(), s.file.base.string(),
               s.runs.size(), s.out_dir.string());
    if (!s.file.fixed.empty()) {
      std::string fixed;
      for (const std::string& o : s.file.fixed) fixed += " " + o;
      fmt::print("every run:{}\n", fixed);
    }
    for (const sweep::SweepRun& run : s.runs) fmt::print("{:04d}  {}\n", run.index, run.label());
    validate_all(s);
    fmt::print("{} runs, every scenario valid\n", s.runs.size());
    return kExitOk;
  } catch (const scenario::ScenarioError& e) {
    return bad_input(e);
  }
}

int sweep_validate_command(const fs::path& sweep_file) {
  SweepRequest r;
  r.sweep_file = sweep_file;
  const std::optional<LoadedSweep> s = load_and_validate(r);
  if (!s) return kExitBadInput;
  fmt::print("{}: ok (sweep of {}: {} runs, every scenario valid)\n", sweep_file.string(),
             s->file.base.filename().string(), s->runs.size());
  return kExitOk;
}

int sweep_run_command(const SweepRequest& request) {
  const std::optional<LoadedSweep> loaded = load_and_validate(request);
  if (!loaded) return kExitBadInput;
  const LoadedSweep& s = *loaded;
  const fs::path exe = testbed_binary();
  std::vector<sweep::RunJob> jobs;
  for (const sweep::SweepRun& run : s.runs) jobs.push_back(make_job(s, run, exe));
  sweep::LocalRunOptions options;
  options.jobs = request.jobs > 0
                     ? request.jobs
                     : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  options.finished_exit_codes = s.file.finished_exit_codes;
  fmt::print("sweep {}: {} runs, {} at a time, into {}\n", s.file.name, jobs.size(), options.jobs,
             s.out_dir.string());
  std::fflush(stdout);
  const std::optional<sweep::LocalRunSummary> ran = run_jobs(jobs, options);
  if (!ran) return kExitBadInput;
  const sweep::LocalRunSummary& sum = *ran;
  print_summary(sum);
  if (sum.interrupted) return kExitInterrupted;
  if (!sum.failed.empty()) {
    fmt::print("`testbed sweep collect {}` lists them with their messages\n",
               request.sweep_file.string());
    return kExitRunsFailed;
  }
  return sum.held.empty() ? kExitOk : kExitRunsFailed;
}

int sweep_run_one_command(const SweepRequest& request) {
  LoadedSweep s;
  try {
    s = load_sweep(request);
    if (request.index < 0 || request.index >= static_cast<int>(s.runs.size())) {
      throw scenario::ScenarioError("--index", "",
                                    fmt::format("{} is not a run of {} (0 to {})", request.index,
                                                request.sweep_file.string(), s.runs.size() - 1));
    }
    validate_run(s, s.runs[static_cast<size_t>(request.index)]);
  } catch (const scenario::ScenarioError& e) {
    return bad_input(e);
  }
  sweep::LocalRunOptions options;
  options.finished_exit_codes = s.file.finished_exit_codes;
  const sweep::RunJob job =
      make_job(s, s.runs[static_cast<size_t>(request.index)], testbed_binary());
  const std::optional<sweep::LocalRunSummary> sum = run_jobs({job}, options);
  if (!sum) return kExitBadInput;
  if (sum->interrupted) return kExitInterrupted;
  if (!sum->held.empty()) return kExitRunsFailed;
  if (!sum->failed.empty()) return sweep::read_run_record(job.dir).exit_code;
  return kExitOk;
}

int sweep_submit_command(const SweepRequest& request) {
  const std::optional<LoadedSweep> loaded = load_and_validate(request);
  if (!loaded) return kExitBadInput;
  const LoadedSweep& s = *loaded;
  sweep::SlurmScriptInput in;
  in.job_name = "testbed-" + s.file.name;
  in.testbed_binary = testbed_binary();
  in.sweep_file = s.file.file;
  in.out_dir = s.out_dir;
  in.log_dir = s.out_dir / "slurm";
  for (const sweep::SweepRun& run : s.runs) {
    if (sweep::read_run_record(sweep::run_dir(s.out_dir, run.index)).state !=
        sweep::RunRecord::State::kFinished) {
      in.indices.push_back(run.index);
    }
  }
  if (in.indices.empty()) {
    fmt::print("sweep {}: all {} runs finished; nothing to submit\n", s.file.name, s.runs.size());
    return kExitOk;
  }
  const std::string script = sweep::slurm_batch_script(in, request.slurm);
  if (request.dry_run) {
    fmt::print("{}", script);
    return kExitOk;
  }
  const fs::path script_file = in.log_dir / (s.file.name + ".sbatch");
  try {
    fs::create_directories(in.log_dir);
    std::ofstream(script_file, std::ios::binary | std::ios::trunc) << script;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}: {}\n", script_file.string(), e.what());
    return kExitBadInput;
  }
  const sweep::SubmitResult submit = sweep::submit_batch_script(script_file);
  if (!submit.submitted) {
    fmt::print(stderr, "error: sbatch {} failed: {}\n", script_file.string(), submit.error);
    return kExitHardwareFault;
  }
  fmt::print("submitted job {} ({} array tasks); script {}\n", submit.job_id, in.indices.size(),
             script_file.string());
  return kExitOk;
}

int sweep_collect_command(const SweepRequest& request) {
  try {
    const LoadedSweep s = load_sweep(request);
    const sweep::CollectSummary sum = sweep::collect_sweep(s.file, s.runs, s.out_dir);
    fmt::print("{}: {} runs, {} finished, {} failed, {} missing\n", sum.table.string(),
               s.runs.size(), sum.finished, sum.failed.size(), sum.missing.size());
    for (const sweep::FailedRun& f : sum.failed) {
      fmt::print("failed: run {:04d} (exit {}): {}\n", f.index, f.exit_code, f.message);
    }
    if (!sum.missing.empty()) {
      std::string list;
      for (int i : sum.missing) list += fmt::format("{}{:04d}", list.empty() ? "" : ", ", i);
      fmt::print("missing: {} (not run yet, or interrupted: `testbed sweep run` does them)\n",
                 list);
    }
    fmt::print("{}\n", sum.report.string());
    return kExitOk;
  } catch (const scenario::ScenarioError& e) {
    return bad_input(e);
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitHardwareFault;
  }
}

}  // namespace testbed::app
