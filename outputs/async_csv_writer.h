#pragma once
// A CSV file written by its own thread: the control loop hands over rows through a bounded
// queue and never waits for formatting or the disk. The file is the one CsvWriter writes (same
// header, same shortest round-trip numbers), so a log is byte-identical whichever writer made it.
//
// When the queue is full the policy decides, and either way it is counted and reported:
//   block: the producer waits for room (sim: the run stays deterministic, nothing is lost);
//   drop:  the row is dropped (real time: a control cycle must not wait for a disk).
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "outputs/csv_writer.h"

namespace testbed::outputs {

enum class QueueFullPolicy { block, drop };

struct WriterStats {
  std::size_t capacity_rows = 0;
  std::size_t high_water_rows = 0;  // the most rows ever waiting
  long full_events = 0;             // rows that met a full queue (waited or were dropped)
  long dropped_rows = 0;            // under the drop policy
  long rows_written = 0;
};

class AsyncCsvWriter {
 public:
  AsyncCsvWriter(const std::filesystem::path& file, std::vector<std::string> columns,
                 std::size_t capacity_rows = 16384,
                 QueueFullPolicy policy = QueueFullPolicy::block);
  ~AsyncCsvWriter();  // writes what is queued, then closes
  AsyncCsvWriter(const AsyncCsvWriter&) = delete;
  AsyncCsvWriter& operator=(const AsyncCsvWriter&) = delete;

  // Queues one row (exactly as many values as columns; checked here, on the caller's thread).
  void row(std::vector<double> values);
  // Returns when every row queued so far is written and flushed to the file. Throws
  // std::runtime_error when the writer thread failed (disk full, folder gone).
  void flush();
  // True once a write has failed (one atomic load: the control loop asks every cycle); the
  // file then ends at its last whole row and later rows are dropped.
  bool failed() const { return failed_.load(std::memory_order_relaxed); }
  // The failure, naming the file and the system's error; empty while none.
  std::string failure() const;
  WriterStats stats() const;
  std::size_t columns() const { return columns_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  void run();

  std::filesystem::path file_;
  std::size_t columns_;
  std::size_t capacity_;
  QueueFullPolicy policy_;
  std::unique_ptr<CsvWriter> csv_;  // touched by the writer thread only (after construction)

  mutable std::mutex mutex_;
  std::condition_variable has_work_, has_room_, drained_;
  std::deque<std::vector<double>> queue_;
  bool stopping_ = false;
  long flush_requests_ = 0, flushes_done_ = 0;
  bool writing_ = false;
  std::string error_;
  std::atomic<bool> failed_{false};
  WriterStats stats_;
  std::thread thread_;
};

}  // namespace testbed::outputs
