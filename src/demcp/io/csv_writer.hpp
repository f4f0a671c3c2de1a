// SPDX-License-Identifier: MIT
// The stress-strain curve file (docs/outputs.md): a header line, then one row per
// record. Each row is one write(2) of the whole line, so a killed run leaves only complete rows; a
// torn last line (disk full) has no newline and truncate_csv_after_step drops it.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace demcp {

class CsvWriter {
 public:
  // Creates (or empties) `path` and writes the header line `columns` joined by commas.
  // Column names must not contain a comma, quote or line break (std::invalid_argument).
  CsvWriter(std::filesystem::path path, std::vector<std::string> columns);

  // Restart: truncate_csv_after_step(path, keep_up_to_step), then appends to the file. Throws
  // std::runtime_error naming the path if it is missing or its header differs from `columns`.
  static CsvWriter reopen(std::filesystem::path path, std::vector<std::string> columns,
                          std::int64_t keep_up_to_step);

  ~CsvWriter();
  CsvWriter(CsvWriter&& other) noexcept;
  CsvWriter& operator=(CsvWriter&&) = delete;
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // Appends one row of columns().size() values, each as %.17g so it reads back (strtod) to the same
  // double, NaN as "nan". The line reaches the kernel before row returns (no user-space buffer); it is
  // not fsynced. Reuses one buffer: no allocation once the longest row has been seen.
  void row(const double* values);

  // Keeps the header and the rows whose `step` column is <= step, then appends after them. Throws
  // std::runtime_error naming the path if the file's header differs from columns().
  void truncate_after_step(std::int64_t step);

  const std::vector<std::string>& columns() const { return columns_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  struct Append {};
  CsvWriter(Append, std::filesystem::path path, std::vector<std::string> columns);
  void write_all(const std::string& text);

  std::filesystem::path path_;
  std::vector<std::string> columns_;
  int fd_ = -1;
  std::string line_;
};

// Rewrites the CSV at `path` atomically, keeping its header and the complete rows whose `step` column
// is <= step; a last line without its newline (a torn write) is dropped. Throws std::runtime_error
// naming the path if the file cannot be read, has no `step` column or holds a row whose step is not
// a number.
void truncate_csv_after_step(const std::filesystem::path& path, std::int64_t step);

}  // namespace demcp
