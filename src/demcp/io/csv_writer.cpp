// SPDX-License-Identifier: MIT
#include "demcp/io/csv_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "demcp/io/atomic_file.hpp"
#include "demcp/util/error.hpp"

namespace demcp {
namespace {

// A CSV that cannot be written or read back on resume is the disk's or the run folder's fault (full,
// read-only, edited or truncated), not the program's: bad input.
[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw InputError("CSV '" + path.string() + "': " + what);
}

std::string join_header(const std::vector<std::string>& columns) {
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].find_first_of(",\"\r\n") != std::string::npos)
      throw std::invalid_argument("CSV column name '" + columns[i] + "' contains a comma, quote or line break");
    if (i > 0) header += ',';
    header += columns[i];
  }
  return header + '\n';
}

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, std::string("cannot open for reading: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Copies field `index` of the comma-separated `line` into `out`; false if the line has fewer fields.
bool field(const std::string& line, std::size_t index, std::string& out) {
  std::size_t begin = 0;
  for (std::size_t i = 0; i < index; ++i) {
    begin = line.find(',', begin);
    if (begin == std::string::npos) return false;
    ++begin;
  }
  out = line.substr(begin, line.find(',', begin) - begin);
  return true;
}

}  // namespace

CsvWriter::CsvWriter(std::filesystem::path path, std::vector<std::string> columns)
    : path_(std::move(path)), columns_(std::move(columns)) {
  const std::string header = join_header(columns_);
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(path_, std::string("cannot create: ") + std::strerror(errno));
  write_all(header);
}

CsvWriter::CsvWriter(Append, std::filesystem::path path, std::vector<std::string> columns)
    : path_(std::move(path)), columns_(std::move(columns)) {}

CsvWriter CsvWriter::reopen(std::filesystem::path path, std::vector<std::string> columns,
                            std::int64_t keep_up_to_step) {
  CsvWriter w(Append{}, std::move(path), std::move(columns));
  w.truncate_after_step(keep_up_to_step);
  return w;
}

CsvWriter::~CsvWriter() {
  if (fd_ >= 0) ::close(fd_);
}

CsvWriter::CsvWriter(CsvWriter&& other) noexcept
    : path_(std::move(other.path_)), columns_(std::move(other.columns_)), fd_(other.fd_),
      line_(std::move(other.line_)) {
  other.fd_ = -1;
}

void CsvWriter::truncate_after_step(std::int64_t step) {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  // Check the header first, so a file of another run (other columns) is never cut.
  const std::string header = join_header(columns_);
  std::ifstream in(path_, std::ios::binary);
  std::string first;
  if (!in) fail(path_, std::string("cannot open it to continue the run: ") + std::strerror(errno));
  if (!std::getline(in, first)) fail(path_, "it is empty: no header to continue the run from");
  if (first + '\n' != header)
    fail(path_, "header '" + first + "' differs from the columns of this run '" + header.substr(0, header.size() - 1) +
                    "'");
  in.close();
  truncate_csv_after_step(path_, step);
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) fail(path_, std::string("cannot open for appending: ") + std::strerror(errno));
}

void CsvWriter::write_all(const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(path_, std::string("write failed: ") + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
}

void CsvWriter::row(const double* values) {
  // 17 significant digits, sign, point, "e-308": 24 characters per value always suffice.
  constexpr std::size_t max_chars = 32;
  line_.resize(columns_.size() * max_chars + 1);
  std::size_t used = 0;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i > 0) line_[used++] = ',';
    used += static_cast<std::size_t>(std::snprintf(line_.data() + used, max_chars, "%.17g", values[i]));
  }
  line_[used++] = '\n';
  line_.resize(used);
  write_all(line_);
}

void truncate_csv_after_step(const std::filesystem::path& path, std::int64_t step) {
  const std::string text = read_all(path);
  const std::size_t header_end = text.find('\n');
  if (header_end == std::string::npos) fail(path, "no complete header line");
  const std::string header = text.substr(0, header_end);
  std::size_t step_column = 0;
  std::string name;
  while (field(header, step_column, name) && name != "step") ++step_column;
  if (name != "step") fail(path, "no 'step' column in header '" + header + "'");

  std::size_t columns = 1;
  for (const char c : header) columns += c == ',' ? 1 : 0;
  std::string kept = text.substr(0, header_end + 1);
  std::size_t line_begin = header_end + 1;
  int line_no = 1;
  for (std::size_t line_end = text.find('\n', line_begin); line_end != std::string::npos;
       line_begin = line_end + 1, line_end = text.find('\n', line_begin)) {
    ++line_no;
    const std::string line = text.substr(line_begin, line_end - line_begin);
    const auto bad_row = [&](const std::string& what) {
      fail(path, "line " + std::to_string(line_no) + ": " + what + ": '" + line.substr(0, 200) + "'");
    };
    std::string value;
    char* end = nullptr;
    const double row_step = field(line, step_column, value) ? std::strtod(value.c_str(), &end) : 0.0;
    if (end == nullptr || end == value.c_str() || *end != '\0') bad_row("row without a numeric step");
    if (row_step > static_cast<double>(step)) continue;
    // A kept row is read back as the curve so far: every field must be a number.
    for (std::size_t k = 0; k < columns; ++k) {
      if (!field(line, k, value)) bad_row("row of fewer fields than the header's " + std::to_string(columns));
      end = nullptr;
      std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0') bad_row("field " + std::to_string(k + 1) + " '" + value + "' is not a number");
    }
    if (field(line, columns, value)) bad_row("row of more fields than the header's " + std::to_string(columns));
    kept += line + '\n';
  }
  // A last line without its line break was cut by the end of the run that wrote it; it is after the
  // checkpoint's step, so it goes.
  write_file_atomically(path, kept);
}

}  // namespace demcp
