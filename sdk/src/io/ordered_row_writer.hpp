#pragma once
// Writes a large text file of rows: chunks of rows are formatted by several threads into
// their own buffers and written to the stream in order as soon as each is ready, so that
// formatting, the stream's writing (and whatever it does: the host hashes artifacts as it
// writes them) all overlap. Used by points3d_csv.cpp.

#include <cstddef>
#include <functional>
#include <iosfwd>

#include <Eigen/Core>

namespace kinelab::io::detail {

/// Fills `buffer` with rows [begin, end) and returns the end of the text written. The
/// buffer has room for `row_bytes_bound` bytes per row plus kNumberRoom.
using RowFormatter = std::function<char*(char* buffer, Eigen::Index begin, Eigen::Index end)>;

/// Writes rows [0, rows) formatted by `format` to `out` (after nothing else; write a header
/// first), using up to `threads` threads including the caller's; the output is the same for
/// any number. `row_bytes_bound` bounds the text of one row. Memory: a few chunks of about
/// 1 MiB each. Throws kinelab::Error when the stream fails; rethrows an exception of `format`.
void write_rows_in_order(std::ostream& out, Eigen::Index rows, std::size_t row_bytes_bound, unsigned threads,
                         const RowFormatter& format);

}  // namespace kinelab::io::detail
