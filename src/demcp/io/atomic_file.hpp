// SPDX-License-Identifier: MIT
// Write-to-temp-then-rename, so a killed run never leaves a half-written output file: readers see
// either the old content or the new one (rename(2) within one folder is atomic on POSIX).
#pragma once
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string_view>

namespace demcp {

// Replaces `path` with `content`: writes `<path>.tmp.<pid>`, flushes and fsyncs it, renames it over
// `path`. Throws std::runtime_error naming the path on failure; then `path` is untouched and the
// temporary file is removed.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// As write_file_atomically, but never replaces an existing `path`: the temporary file is hard-linked
// to `path`, which fails atomically when `path` exists, even against another process writing it at
// the same moment. Then it throws InputError naming `path`, and `path` keeps its earlier content.
void write_new_file_atomically(const std::filesystem::path& path, std::string_view content);

// Streaming form of write_file_atomically for large outputs (VTU frames, checkpoints): write to
// stream(), then commit(). Destroyed without commit (an exception, an early return), it removes its
// temporary file and leaves `path` as it was.
class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::filesystem::path path);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ostream& stream() { return out_; }
  // Flushes, fsyncs and renames the temporary file over the target. Throws std::runtime_error naming
  // the path if any write failed (the stream went bad) or the rename failed; `path` is then untouched.
  void commit();

  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& temp_path() const { return temp_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path temp_;
  std::ofstream out_;
  bool finished_ = false;
};

// `<path>.tmp.<pid>`: in the target's own folder, so the final rename never crosses file systems.
std::filesystem::path atomic_temp_path(const std::filesystem::path& path);

// Removes the temporary files (`*.tmp.<pid>`) that a killed process left in `dir`, and in its
// subfolders when `recursive`: those whose pid is no longer alive, or is this process's own (a
// dead writer's pid reused; a command calls this before it writes anything). Files of a live
// process are kept, as it may be writing them. Returns how many were removed.
std::size_t remove_stale_temp_files(const std::filesystem::path& dir, bool recursive);

// The same for the temporary files of one output, `<path>.tmp.<pid>`, in a folder that may hold
// other people's files.
std::size_t remove_stale_temp_files_of(const std::filesystem::path& path);

}  // namespace demcp
