#include "outputs/async_csv_writer.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace testbed::outputs {

namespace {
// The writer wakes when this many rows wait (or on flush, or every 50 ms): one wake-up per
// batch instead of one per row keeps the control thread's hand-over to a lock and a push.
constexpr std::size_t kBatchRows = 64;
}  // namespace

AsyncCsvWriter::AsyncCsvWriter(const std::filesystem::path& file, std::vector<std::string> columns,
                               std::size_t capacity_rows, QueueFullPolicy policy)
    : file_(file),
      columns_(columns.size()),
      capacity_(std::max<std::size_t>(capacity_rows, 1)),
      policy_(policy),
      // The header is written (and the file created) here, so a bad path fails at once.
      csv_(std::make_unique<CsvWriter>(file, std::move(columns), 1 << 30)) {
  stats_.capacity_rows = capacity_;
  thread_ = std::thread([this] { run(); });
}

AsyncCsvWriter::~AsyncCsvWriter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  has_work_.notify_all();
  thread_.join();
}

void AsyncCsvWriter::row(std::vector<double> values) {
  if (values.size() != columns_) {
    throw std::logic_error(fmt::format("{}: row has {} values for {} columns", file_.string(),
                                       values.size(), columns_));
  }
  std::unique_lock<std::mutex> lock(mutex_);
  if (!error_.empty()) return;  // the file ends at its last whole row (failure() says why)
  if (queue_.size() >= capacity_) {
    ++stats_.full_events;
    if (policy_ == QueueFullPolicy::drop) {
      ++stats_.dropped_rows;
      return;
    }
    has_work_.notify_one();
    has_room_.wait(lock, [&] { return queue_.size() < capacity_ || !error_.empty(); });
    if (!error_.empty()) return;  // reported by flush()
  }
  queue_.push_back(std::move(values));
  stats_.high_water_rows = std::max(stats_.high_water_rows, queue_.size());
  if (queue_.size() == kBatchRows) has_work_.notify_one();
}

void AsyncCsvWriter::flush() {
  std::unique_lock<std::mutex> lock(mutex_);
  const long ticket = ++flush_requests_;
  has_work_.notify_one();
  drained_.wait(lock, [&] { return flushes_done_ >= ticket || !error_.empty(); });
  if (!error_.empty()) throw std::runtime_error(error_);
}

std::string AsyncCsvWriter::failure() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

WriterStats AsyncCsvWriter::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void AsyncCsvWriter::run() {
  std::deque<std::vector<double>> batch;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    has_work_.wait_for(lock, std::chrono::milliseconds(50), [&] {
      return stopping_ || queue_.size() >= kBatchRows || flush_requests_ > flushes_done_;
    });
    batch.swap(queue_);
    const long flush_ticket = flush_requests_;
    const bool stop = stopping_;
    lock.unlock();
    has_room_.notify_all();
    std::string failure;
    try {
      for (const auto& r : batch) csv_->row(r);
      // Every batch goes to the OS: a run that crashes keeps its log up to the last batch.
      if (!batch.empty() || flush_ticket > flushes_done_ || stop) csv_->flush();
      if (!csv_->good()) failure = csv_->error();
    } catch (const std::exception& e) {
      failure = e.what();
    }
    const long written = static_cast<long>(batch.size());
    batch.clear();
    lock.lock();
    stats_.rows_written += written;
    if (!failure.empty() && error_.empty()) {
      error_ = failure;
      failed_.store(true, std::memory_order_relaxed);
    }
    if (flush_ticket > flushes_done_) flushes_done_ = flush_ticket;
    drained_.notify_all();
    has_room_.notify_all();
    if (stop && queue_.empty()) return;
  }
}

}  // namespace testbed::outputs
