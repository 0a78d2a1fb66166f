#include "ordered_row_writer.hpp"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <ostream>
#include <system_error>
#include <thread>
#include <vector>

#include "kinelab/error.hpp"
#include "number_text.hpp"

namespace kinelab::io::detail {
namespace {

/// Buffer room per chunk: large enough that the per-chunk hand-over is negligible, small
/// enough that a chunk's text (typically a third of its room) is still in cache when written.
constexpr std::size_t kChunkRoomBytes = std::size_t{1} << 20;

void check(const std::ostream& out) {
  if (!out) throw Error("CSV output failed (disk full or the file could not be written)");
}

/// The chunks of rows, their buffers (a ring: chunk c uses slot c % slots) and who does what.
/// Chunk c may be formatted once chunk c − slots has been written (its slot is free); the
/// calling thread writes chunks in order, and formats when the next chunk is not ready.
class ChunkPipeline {
 public:
  ChunkPipeline(std::ostream& out, Eigen::Index rows, Eigen::Index chunk_rows, std::size_t room, unsigned slots,
                const RowFormatter& format)
      : out_(out), rows_(rows), chunk_rows_(chunk_rows), chunks_((rows + chunk_rows - 1) / chunk_rows),
        format_(format), buffers_(slots), ready_(slots, nullptr) {
    for (auto& b : buffers_) b.reset(new char[room]);  // not zero-filled: untouched pages cost nothing
  }

  /// The calling thread: writes every chunk in order, formatting whenever it would wait.
  void run_writer() {
    std::unique_lock lock(mutex_);
    while (next_write_ < chunks_ && !error_) {
      const std::size_t slot = static_cast<std::size_t>(next_write_) % buffers_.size();
      if (char* end = ready_[slot]) {
        lock.unlock();
        try {
          out_.write(buffers_[slot].get(), end - buffers_[slot].get());
          check(out_);
        } catch (...) {
          lock.lock();
          fail(std::current_exception());
          break;
        }
        lock.lock();
        ready_[slot] = nullptr;
        ++next_write_;
        changed_.notify_all();
      } else if (!format_next(lock)) {
        changed_.wait(lock);
      }
    }
  }

  /// A helper thread: formats chunks until none is left.
  void run_formatter() {
    std::unique_lock lock(mutex_);
    while (next_format_ < chunks_ && !error_)
      if (!format_next(lock)) changed_.wait(lock);
  }

  /// The first exception of a formatter or the writer, or null.
  std::exception_ptr error() const { return error_; }

 private:
  /// Formats the next chunk when its slot is free (with `lock` released meanwhile); false
  /// when there is nothing to format now.
  bool format_next(std::unique_lock<std::mutex>& lock) {
    if (next_format_ >= chunks_ || next_format_ >= next_write_ + static_cast<Eigen::Index>(buffers_.size()))
      return false;
    const Eigen::Index c = next_format_++;
    const std::size_t slot = static_cast<std::size_t>(c) % buffers_.size();
    lock.unlock();
    char* end = nullptr;
    std::exception_ptr error;
    try {
      const Eigen::Index begin = c * chunk_rows_;
      end = format_(buffers_[slot].get(), begin, std::min(rows_, begin + chunk_rows_));
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error) fail(error);
    else ready_[slot] = end;
    changed_.notify_all();
    return true;
  }

  void fail(std::exception_ptr e) {
    if (!error_) error_ = std::move(e);
    changed_.notify_all();
  }

  std::ostream& out_;
  const Eigen::Index rows_, chunk_rows_, chunks_;
  const RowFormatter& format_;
  std::vector<std::unique_ptr<char[]>> buffers_;
  std::vector<char*> ready_;  // per slot: the end of its formatted text, or null
  std::mutex mutex_;
  std::condition_variable changed_;
  Eigen::Index next_format_ = 0, next_write_ = 0;
  std::exception_ptr error_;
};

}  // namespace

void write_rows_in_order(std::ostream& out, Eigen::Index rows, std::size_t row_bytes_bound, unsigned threads,
                         const RowFormatter& format) {
  const auto chunk_rows = static_cast<Eigen::Index>(std::max<std::size_t>(1, kChunkRoomBytes / row_bytes_bound));
  const std::size_t room = static_cast<std::size_t>(chunk_rows) * row_bytes_bound + kNumberRoom;
  const Eigen::Index chunks = (rows + chunk_rows - 1) / chunk_rows;
  const unsigned workers = static_cast<unsigned>(std::clamp<Eigen::Index>(threads, 1, std::max<Eigen::Index>(chunks, 1)));
  if (workers == 1) {
    const std::unique_ptr<char[]> buffer(new char[room]);
    for (Eigen::Index begin = 0; begin < rows; begin += chunk_rows) {
      const char* end = format(buffer.get(), begin, std::min(rows, begin + chunk_rows));
      out.write(buffer.get(), end - buffer.get());
      check(out);
    }
  } else {
    // Three slots per thread: formatters run ahead while a chunk is being written.
    ChunkPipeline pipeline(out, rows, chunk_rows, room, 3 * workers, format);
    std::vector<std::thread> helpers;
    try {
      for (unsigned w = 1; w < workers; ++w) helpers.emplace_back([&] { pipeline.run_formatter(); });
    } catch (const std::system_error&) {  // no more threads: the ones started (and this one) do it all
    }
    pipeline.run_writer();
    for (auto& h : helpers) h.join();
    if (pipeline.error()) std::rethrow_exception(pipeline.error());
  }
  out.flush();
  check(out);
}

}  // namespace kinelab::io::detail
