#include "kinelab/io/csv_table.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <exception>
#include <functional>
#include <memory>
#include <thread>
#include <utility>

#include "file_view.hpp"
#include "kinelab/error.hpp"
#include "kinelab/utf8_text.hpp"

namespace kinelab::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool is_blank(char c) { return c == ' ' || c == '\t'; }

/// One line of the text without its line ending.
struct Line {
  const char* begin;
  const char* end;
};

/// Splits the text into lines lazily; counts line numbers.
class LineCursor {
 public:
  LineCursor(const char* begin, const char* end, std::size_t lines_before = 0)
      : p_(begin), end_(end), line_number_(lines_before) {}
  /// Where the next line starts.
  const char* position() const { return p_; }
  /// Number of the last line returned.
  std::size_t line_number() const { return line_number_; }
  /// The next line (false at the end of the text). `number` is its 1-based line number.
  bool next(Line& line, std::size_t& number) {
    if (p_ >= end_) return false;
    const char* nl = static_cast<const char*>(std::memchr(p_, '\n', static_cast<std::size_t>(end_ - p_)));
    const char* line_end = nl ? nl : end_;
    line.begin = p_;
    line.end = line_end;
    if (line.end > line.begin && line.end[-1] == '\r') --line.end;
    p_ = nl ? nl + 1 : end_;
    number = ++line_number_;
    return true;
  }

 private:
  const char* p_;
  const char* end_;
  std::size_t line_number_;
};

bool blank_line(const Line& line) {
  for (const char* c = line.begin; c < line.end; ++c)
    if (!is_blank(*c)) return false;
  return true;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

/// Reads one cell starting at `p` (quoted or not); returns its text and moves `p` to the
/// delimiter or the end of the line. Quotes are removed, "" inside quotes is a quote.
std::string read_text_cell(const char*& p, const char* end, char delimiter, const std::string& where) {
  while (p < end && is_blank(*p)) ++p;
  std::string out;
  if (p < end && *p == '"') {
    ++p;
    for (;;) {
      if (p >= end) throw DataError(where + ": a quoted cell is not closed on this line");
      if (*p == '"') {
        if (p + 1 < end && p[1] == '"') {
          out.push_back('"');
          p += 2;
          continue;
        }
        ++p;
        break;
      }
      out.push_back(*p++);
    }
    while (p < end && is_blank(*p)) ++p;
    if (p < end && *p != delimiter)
      throw DataError(where + ": text after the closing quote of \"" + out + "\"");
    return out;
  }
  const char* begin = p;
  while (p < end && *p != delimiter) ++p;
  return std::string(trim(std::string_view(begin, static_cast<std::size_t>(p - begin))));
}

/// Refuses a name (header or text cell) that is not UTF-8 or holds control characters:
/// such bytes would go on into outputs, messages and run.json.
void check_text(const std::string& cell, const std::string& where, const std::string& what) {
  const bool utf8 = first_invalid_utf8(cell) == std::string_view::npos;
  const bool control = std::any_of(cell.begin(), cell.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 0x20 || u == 0x7F;
  });
  if (utf8 && !control) return;
  throw DataError(where + ": " + what + (utf8 ? " has a control character" : " is not UTF-8 text") + " ('" +
                  printable_text(cell) + "'); save the file as UTF-8 text (Excel: 'CSV UTF-8')");
}

std::vector<std::string> split_header(const Line& line, char delimiter, const std::string& where) {
  std::vector<std::string> cells;
  const char* p = line.begin;
  for (;;) {
    cells.push_back(read_text_cell(p, line.end, delimiter, where));
    check_text(cells.back(), where, "column " + std::to_string(cells.size()));
    if (p >= line.end) break;
    ++p;  // delimiter
  }
  return cells;
}

/// Number of '\n' in [begin, end). Counted 255 bytes at a time into a byte counter, which
/// compilers vectorise into byte compares and adds (std::count widens every byte to 64 bits).
std::size_t count_newlines(const char* begin, const char* end) {
  std::size_t total = 0;
  while (begin < end) {
    const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(end - begin), 255);
    std::uint8_t count = 0;
    for (std::size_t i = 0; i < n; ++i) count = static_cast<std::uint8_t>(count + (begin[i] == '\n'));
    total += count;
    begin += n;
  }
  return total;
}

/// Exact powers of ten 10^0 .. 10^22 (all representable in a double).
constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/// Fast path for the numbers trajectory files are made of: [-]digits[.digits] with at most
/// 15 significant digits and no exponent. Then the digits form an integer m < 10^15 < 2^53
/// and the value is m / 10^f with both operands exact doubles, so the one correctly
/// rounded division gives the correctly rounded value (Clinger 1990), the same double
/// std::from_chars gives. Returns the end of the number, or nullptr when the cell does not
/// have that form (the caller then uses std::from_chars).
const char* parse_short_decimal(const char* p, const char* end, double& value) {
  const char* q = p;
  const bool negative = q < end && *q == '-';
  if (negative) ++q;
  std::uint64_t mantissa = 0;
  int digits = 0, fraction = 0;
  while (q < end && static_cast<unsigned>(*q - '0') < 10u) {
    mantissa = mantissa * 10 + static_cast<unsigned>(*q - '0');
    ++digits;
    ++q;
  }
  if (q < end && *q == '.') {
    ++q;
    while (q < end && static_cast<unsigned>(*q - '0') < 10u) {
      mantissa = mantissa * 10 + static_cast<unsigned>(*q - '0');
      ++digits;
      ++fraction;
      ++q;
    }
  }
  if (digits == 0 || digits > 15) return nullptr;
  if (q < end && (*q == 'e' || *q == 'E')) return nullptr;  // exponent: from_chars
  const double v = static_cast<double>(mantissa) / kPow10[fraction];
  value = negative ? -v : v;
  return q;
}

std::string line_prefix(const std::string& source, std::size_t line) {
  return source + ":" + std::to_string(line);
}

std::string cell_excerpt(const char* begin, const char* end, char delimiter) {
  const char* stop = begin;
  while (stop < end && *stop != delimiter && stop - begin < 40) ++stop;
  return printable_text(std::string_view(begin, static_cast<std::size_t>(stop - begin)));
}

/// Parses the numeric cells of one data line into `out` (`columns` values). Text columns
/// (sorted `text_cols`) are appended to `text`.
void parse_row(const Line& line, std::size_t columns, char delimiter, const std::vector<std::size_t>& text_cols,
               const std::vector<std::string>& names, const std::string& source, std::size_t line_number,
               double* out, std::vector<std::string>& text) {
  const char* p = line.begin;
  const char* const end = line.end;
  std::size_t next_text = 0;
  std::size_t col = 0;
  auto column_name = [&](std::size_t c) {
    return c < names.size() ? "column '" + names[c] + "'" : "column " + std::to_string(c + 1);
  };
  for (;; ++col) {
    if (col >= columns) {
      // Count the rest to say how many cells the row has.
      std::size_t cells = columns + 1;
      for (const char* q = p; q < end; ++q)
        if (*q == delimiter) ++cells;
      throw DataError(line_prefix(source, line_number) + ": " + std::to_string(cells) + " cells, but the header has " +
                      std::to_string(columns) + " columns");
    }
    if (next_text < text_cols.size() && text_cols[next_text] == col) {
      text.push_back(read_text_cell(p, end, delimiter, line_prefix(source, line_number)));
      check_text(text.back(), line_prefix(source, line_number), column_name(col));
      out[col] = kNaN;
      ++next_text;
    } else {
      while (p < end && is_blank(*p)) ++p;
      bool quoted = false;
      if (p < end && *p == '"') {
        quoted = true;
        ++p;
      }
      const char* cell_begin = p;
      if (p >= end || *p == delimiter || (quoted && *p == '"')) {
        out[col] = kNaN;  // empty cell: missing
      } else {
        if (*p == '+' && p + 1 < end && p[1] != '-') ++p;
        double v = 0.0;
        if (const char* q = parse_short_decimal(p, end, v)) {  // the common case, exactly
          p = q;
          out[col] = v;
        } else {
          const auto [ptr, ec] = std::from_chars(p, end, v);
          if (ec == std::errc::result_out_of_range)
            throw DataError(line_prefix(source, line_number) + ": " + column_name(col) + ": '" +
                            cell_excerpt(cell_begin, end, delimiter) + "' is out of the range of a double");
          if (ec != std::errc() || ptr == p)
            throw DataError(line_prefix(source, line_number) + ": " + column_name(col) + ": '" +
                            cell_excerpt(cell_begin, end, delimiter) + "' is not a number");
          p = ptr;
          if (std::isinf(v))
            throw DataError(line_prefix(source, line_number) + ": " + column_name(col) + ": '" +
                            cell_excerpt(cell_begin, end, delimiter) +
                            "' is not finite; leave the cell empty (or write NaN) for a missing value");
          out[col] = v;
        }
      }
      if (quoted) {
        if (p >= end || *p != '"')
          throw DataError(line_prefix(source, line_number) + ": " + column_name(col) + ": '" +
                          cell_excerpt(cell_begin - 1, end, delimiter) + "' is not a number");
        ++p;
      }
      while (p < end && is_blank(*p)) ++p;
      if (p < end && *p != delimiter)
        throw DataError(line_prefix(source, line_number) + ": " + column_name(col) + ": '" +
                        cell_excerpt(cell_begin, end, delimiter) + "' is not a number");
    }
    if (p >= end) break;
    ++p;  // delimiter
  }
  if (col + 1 != columns)
    throw DataError(line_prefix(source, line_number) + ": " + std::to_string(col + 1) + " cells, but the header has " +
                    std::to_string(columns) + " columns");
}

/// One part of the data lines, parsed on its own.
struct ParsedPart {
  const char* begin = nullptr;
  const char* end = nullptr;
  std::size_t lines_before = 0;  // lines of the file before this part
  std::size_t first_row = 0;     // where its rows go in the table while parsing
  std::size_t rows = 0;          // rows it parsed
  std::vector<std::string> text; // its text cells
  std::exception_ptr error;
};

}  // namespace

/// The numbers of a table: rows × columns doubles, allocated without zeroing (the parser
/// writes every value; the pages are first touched by the parsing threads).
struct CsvTable::Values {
  std::unique_ptr<double[]> data;
  std::size_t size = 0;  ///< values in use (the allocation may hold more, for skipped lines)

  explicit Values(std::size_t room) : data(std::make_unique_for_overwrite<double[]>(room)), size(room) {}
  Values(const Values& other) : Values(other.size) { std::copy_n(other.data.get(), size, data.get()); }
};

CsvTable::CsvTable() = default;
CsvTable::CsvTable(const CsvTable& other)
    : source(other.source),
      headers(other.headers),
      rows(other.rows),
      columns(other.columns),
      line_numbers(other.line_numbers),
      text_columns(other.text_columns),
      text(other.text),
      values_(other.values_ ? std::make_unique<Values>(*other.values_) : nullptr) {}
CsvTable::CsvTable(CsvTable&& other) noexcept
    : source(std::move(other.source)),
      headers(std::move(other.headers)),
      rows(std::exchange(other.rows, 0)),
      columns(std::exchange(other.columns, 0)),
      line_numbers(std::move(other.line_numbers)),
      text_columns(std::move(other.text_columns)),
      text(std::move(other.text)),
      values_(std::move(other.values_)) {}
CsvTable& CsvTable::operator=(const CsvTable& other) {
  if (this != &other) *this = CsvTable(other);
  return *this;
}
CsvTable& CsvTable::operator=(CsvTable&& other) noexcept {
  if (this == &other) return *this;
  source = std::move(other.source);
  headers = std::move(other.headers);
  rows = std::exchange(other.rows, 0);
  columns = std::exchange(other.columns, 0);
  line_numbers = std::move(other.line_numbers);
  text_columns = std::move(other.text_columns);
  text = std::move(other.text);
  values_ = std::move(other.values_);
  return *this;
}
CsvTable::~CsvTable() = default;

std::span<const double> CsvTable::values() const {
  if (!values_) return {};
  return {values_->data.get(), values_->size};
}

const std::vector<std::string>& CsvTable::names() const {
  static const std::vector<std::string> none;
  return headers.empty() ? none : headers.back();
}

const std::string& CsvTable::text_at(std::size_t row, std::size_t column) const {
  const auto it = std::lower_bound(text_columns.begin(), text_columns.end(), column);
  if (it == text_columns.end() || *it != column)
    throw Error("CsvTable::text_at: column " + std::to_string(column) + " is not a text column");
  const auto k = static_cast<std::size_t>(it - text_columns.begin());
  return text[row * text_columns.size() + k];
}

std::optional<std::size_t> CsvTable::column(std::string_view name) const {
  const auto& n = names();
  for (std::size_t i = 0; i < n.size(); ++i)
    if (n[i] == name) return i;
  return std::nullopt;
}

std::string CsvTable::where(std::size_t row) const {
  return line_prefix(source, row < line_numbers.size() ? line_numbers[row] : 0);
}

CsvTable parse_csv(std::string_view text, std::string source, const CsvReadOptions& options) {
  CsvTable table;
  table.source = std::move(source);
  table.text_columns = options.text_columns;
  std::sort(table.text_columns.begin(), table.text_columns.end());
  table.text_columns.erase(std::unique(table.text_columns.begin(), table.text_columns.end()),
                           table.text_columns.end());

  const char* begin = text.data();
  const char* const end = text.data() + text.size();
  if (text.size() >= 3 && std::memcmp(begin, "\xEF\xBB\xBF", 3) == 0) begin += 3;

  LineCursor cursor(begin, end);
  Line line{};
  std::size_t number = 0;
  while (table.headers.size() < options.header_rows) {
    if (!cursor.next(line, number)) {
      if (table.headers.empty())
        throw DataError(table.source + ": the file is empty; expected a header row");
      throw DataError(table.source + ":" + std::to_string(number) + ": the file ends inside the header (" +
                      std::to_string(options.header_rows) + " header rows expected)");
    }
    if (blank_line(line)) continue;
    table.headers.push_back(split_header(line, options.delimiter, line_prefix(table.source, number)));
  }
  table.columns = table.headers.empty() ? 0 : table.headers.back().size();
  // A European spreadsheet's export: ';' between cells (and often ',' as the decimal mark).
  if (options.delimiter == ',' && table.columns == 1 && table.headers.back()[0].find(';') != std::string::npos)
    throw DataError(table.source + ":" + std::to_string(number) +
                    ": the header is separated by ';', not ','; kinelab reads comma-separated files with '.' "
                    "as the decimal mark (export as 'CSV (comma delimited)' with '.' decimals)");
  for (std::size_t h = 0; h + 1 < table.headers.size(); ++h)
    if (table.headers[h].size() != table.columns)
      throw DataError(table.source + ": header row " + std::to_string(h + 1) + " has " +
                      std::to_string(table.headers[h].size()) + " cells, but the last header row has " +
                      std::to_string(table.columns));

  // The first data line fixes the column count when there is no header.
  const char* const data_begin = cursor.position();
  const std::size_t lines_before = cursor.line_number();
  if (table.columns == 0) {
    LineCursor peek(data_begin, end, lines_before);
    while (peek.next(line, number)) {
      if (blank_line(line)) continue;
      table.columns = 1;
      for (const char* c = line.begin; c < line.end; ++c)
        if (*c == options.delimiter) ++table.columns;
      break;
    }
    if (table.columns == 0) return table;  // no data at all
  }
  for (auto c : table.text_columns)
    if (c >= table.columns)
      throw DataError(table.source + ": text column " + std::to_string(c + 1) + " does not exist (" +
                      std::to_string(table.columns) + " columns)");

  // Split the data into parts at line ends, one per thread (one part for small files),
  // parse them side by side, then join them in order.
  constexpr std::size_t kMinBytesPerPart = std::size_t{1} << 20;
  const auto bytes = static_cast<std::size_t>(end - data_begin);
  const std::size_t parts =
      std::max<std::size_t>(1, std::min<std::size_t>(std::max(1u, options.threads), bytes / kMinBytesPerPart));
  std::vector<ParsedPart> parsed(parts);
  std::vector<const char*> cuts{data_begin};
  for (std::size_t k = 1; k < parts; ++k) {
    const char* cut = data_begin + bytes * k / parts;
    const char* nl = static_cast<const char*>(std::memchr(cut, '\n', static_cast<std::size_t>(end - cut)));
    cuts.push_back(nl ? std::max(nl + 1, cuts.back()) : end);
  }
  cuts.push_back(end);
  // Every line is at most one row: each part gets room for its lines in the one table,
  // writes its rows there, and the parts are then moved together (no second copy).
  std::size_t line_base = lines_before, room = 0;
  for (std::size_t k = 0; k < parts; ++k) {
    const std::size_t newlines = count_newlines(cuts[k], cuts[k + 1]);
    parsed[k].begin = cuts[k];
    parsed[k].end = cuts[k + 1];
    parsed[k].lines_before = line_base;
    parsed[k].first_row = room;
    line_base += newlines;
    room += newlines + 1;
  }
  table.values_ = std::make_unique<CsvTable::Values>(room * table.columns);
  double* const values = table.values_->data.get();
  table.line_numbers.resize(room);
  const auto& names = table.names();
  auto parse_part = [&](ParsedPart& part) {
    try {
      LineCursor lines(part.begin, part.end, part.lines_before);
      Line l{};
      std::size_t n = 0;
      std::size_t row = part.first_row;
      while (lines.next(l, n)) {
        if (blank_line(l)) continue;
        parse_row(l, table.columns, options.delimiter, table.text_columns, names, table.source, n,
                  values + row * table.columns, part.text);
        table.line_numbers[row++] = n;
      }
      part.rows = row - part.first_row;
    } catch (...) {
      part.error = std::current_exception();
    }
  };
  if (parts == 1) {
    parse_part(parsed[0]);
  } else {
    std::vector<std::thread> pool;
    for (std::size_t k = 1; k < parts; ++k) pool.emplace_back(parse_part, std::ref(parsed[k]));
    parse_part(parsed[0]);
    for (auto& t : pool) t.join();
  }
  for (const auto& part : parsed)  // the first error in the file
    if (part.error) std::rethrow_exception(part.error);
  std::size_t rows = 0;
  for (auto& part : parsed) {
    if (part.first_row != rows) {
      std::memmove(values + rows * table.columns, values + part.first_row * table.columns,
                   part.rows * table.columns * sizeof(double));
      std::memmove(table.line_numbers.data() + rows, table.line_numbers.data() + part.first_row,
                   part.rows * sizeof(std::size_t));
    }
    rows += part.rows;
    if (table.text.empty()) table.text = std::move(part.text);
    else for (auto& t : part.text) table.text.push_back(std::move(t));
  }
  table.values_->size = rows * table.columns;
  table.line_numbers.resize(rows);
  table.rows = table.line_numbers.size();
  return table;
}

std::string read_text_file(const std::filesystem::path& file) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(file.c_str(), "rb"), &std::fclose);
  if (!f) throw DataError(file.string() + ": cannot open the file (" + std::strerror(errno) + ")");
  std::string text;
  if (std::fseek(f.get(), 0, SEEK_END) == 0) {
    const long size = std::ftell(f.get());
    if (size > 0) text.resize(static_cast<std::size_t>(size));
    std::rewind(f.get());
  }
  std::size_t got = text.empty() ? 0 : std::fread(text.data(), 1, text.size(), f.get());
  text.resize(got);
  // Files whose size was not known up front (pipes) or that grew: read the rest.
  char buffer[65536];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f.get())) > 0;) text.append(buffer, n);
  if (std::ferror(f.get())) throw DataError(file.string() + ": read error (" + std::strerror(errno) + ")");
  return text;
}

CsvTable read_csv(const std::filesystem::path& file, const CsvReadOptions& options) {
  const detail::FileView view(file);
  return parse_csv(view.text(), file.string(), options);
}

}  // namespace kinelab::io
