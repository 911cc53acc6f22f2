// The log writer thread: the same file as the synchronous writer, byte for byte; everything
// flushed is on disk while the writer lives; a full queue is counted, and rows are dropped only
// under the drop policy and then counted exactly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "outputs/async_csv_writer.h"

namespace testbed::outputs {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::vector<double>> random_rows(int n, int columns) {
  std::mt19937 rng(5);
  std::normal_distribution<double> x(0.0, 1e3);
  std::vector<std::vector<double>> rows(static_cast<size_t>(n));
  for (auto& r : rows) {
    for (int c = 0; c < columns; ++c) r.push_back(x(rng));
  }
  return rows;
}

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("testbed_outputs_test_" + name + ".csv");
}

TEST(AsyncCsvWriter, WritesTheSameBytesAsTheSynchronousWriter) {
  const auto rows = random_rows(5000, 7);
  const std::vector<std::string> columns{"a", "b", "c", "d", "e", "f", "g"};
  const fs::path sync_file = temp_file("sync"), async_file = temp_file("async");
  {
    CsvWriter sync(sync_file, columns);
    for (const auto& r : rows) sync.row(r);
  }
  WriterStats stats;
  {
    AsyncCsvWriter async(async_file, columns, 64, QueueFullPolicy::block);
    for (const auto& r : rows) async.row(r);
    async.flush();
    stats = async.stats();
  }
  EXPECT_EQ(read_file(async_file), read_file(sync_file));
  EXPECT_EQ(stats.rows_written, 5000);
  EXPECT_EQ(stats.dropped_rows, 0);  // the block policy loses nothing, however full
  EXPECT_LE(stats.high_water_rows, 64u);
}

TEST(AsyncCsvWriter, FlushedRowsAreOnDiskWhileTheWriterLives) {
  const fs::path file = temp_file("flushed");
  AsyncCsvWriter w(file, {"t_s", "x"});
  for (int i = 0; i < 10; ++i) w.row({i * 0.1, 2.0 * i});
  w.flush();
  const std::string on_disk = read_file(file);
  EXPECT_EQ(on_disk.rfind("t_s,x\n0,0\n0.1,2\n", 0), 0u) << on_disk;
  EXPECT_EQ(std::count(on_disk.begin(), on_disk.end(), '\n'), 11);
}

TEST(AsyncCsvWriter, DropPolicyCountsEveryRowItDoesNotWrite) {
  const auto rows = random_rows(20000, 3);
  const fs::path file = temp_file("drop");
  WriterStats stats;
  {
    AsyncCsvWriter w(file, {"a", "b", "c"}, 2, QueueFullPolicy::drop);
    for (const auto& r : rows) w.row(r);
    w.flush();
    stats = w.stats();
  }
  // Whatever the writer thread kept up with: written + dropped = queued, and the file holds
  // exactly the written rows, in order.
  EXPECT_EQ(stats.rows_written + stats.dropped_rows, 20000);
  EXPECT_EQ(stats.full_events, stats.dropped_rows);
  const std::string text = read_file(file);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), stats.rows_written + 1);
}

TEST(AsyncCsvWriter, RejectsARowOfTheWrongWidthOnTheCallersThread) {
  AsyncCsvWriter w(temp_file("width"), {"a", "b"});
  EXPECT_THROW(w.row({1.0}), std::logic_error);
}

TEST(AsyncCsvWriter, ABadPathFailsAtOnce) {
  EXPECT_THROW(AsyncCsvWriter(fs::path("/nonexistent/dir/log.csv"), {"a"}), std::runtime_error);
}

}  // namespace
}  // namespace testbed::outputs
