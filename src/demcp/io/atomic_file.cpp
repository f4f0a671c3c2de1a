// SPDX-License-Identifier: MIT
#include "demcp/io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "demcp/util/error.hpp"

namespace demcp {
namespace {

// A write that fails is the disk's or the folder's (full, read-only, over a quota or a file-size
// limit), not the program's: bad input, with the system's reason.
[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what, int err) {
  throw InputError("cannot write '" + path.string() + "': " + what +
                   (err != 0 ? std::string(": ") + std::strerror(err) : std::string()));
}

// fsync by name: std::ofstream does not expose its descriptor, and fsync on a read-only descriptor
// flushes the file's dirty pages all the same (POSIX: it applies to the file, not the descriptor).
void fsync_path(const std::filesystem::path& file, const std::filesystem::path& target) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(target, "open for fsync", errno);
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) fail(target, "fsync", err);
}

// Makes the rename itself durable. Some file systems refuse fsync on a folder (EINVAL); the rename
// is still atomic there, only its durability across a power cut is not guaranteed, so that is no error.
void fsync_parent_folder(const std::filesystem::path& path) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

void rename_over(const std::filesystem::path& temp, const std::filesystem::path& path) {
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    fail(path, "rename from '" + temp.string() + "'", err);
  }
  fsync_parent_folder(path);
}

}  // namespace

std::filesystem::path atomic_temp_path(const std::filesystem::path& path) {
  std::filesystem::path temp = path;
  temp += ".tmp." + std::to_string(::getpid());
  return temp;
}

namespace {

// Writes `content` to `temp` (the temporary name of `path`) and fsyncs it; on failure removes it.
void write_temp(const std::filesystem::path& temp, const std::filesystem::path& path, std::string_view content) {
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "create '" + temp.string() + "'", errno);
  const auto abandon = [&](const std::string& what, int err) {
    ::close(fd);
    ::unlink(temp.c_str());
    fail(path, what, err);
  };
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      abandon("write", errno);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) abandon("fsync", errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    fail(path, "close", err);
  }
}

// The digits of a `.tmp.<pid>` suffix as a pid, or 0 when `name` has no such suffix.
pid_t temp_file_pid(const std::string& name) {
  const auto at = name.rfind(".tmp.");
  if (at == std::string::npos || at == 0) return 0;
  const std::string digits = name.substr(at + 5);
  if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) return 0;
  return static_cast<pid_t>(std::stol(digits));
}

bool stale(pid_t pid) { return pid == ::getpid() || (::kill(pid, 0) != 0 && errno == ESRCH); }

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path temp = atomic_temp_path(path);
  write_temp(temp, path, content);
  rename_over(temp, path);
}

void write_new_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path temp = atomic_temp_path(path);
  write_temp(temp, path, content);
  const int rc = ::link(temp.c_str(), path.c_str());
  const int err = errno;
  ::unlink(temp.c_str());
  if (rc != 0 && err == EEXIST)
    throw InputError("'" + path.string() + "' already exists (written meanwhile by another process?); it is kept");
  if (rc != 0) fail(path, "link from '" + temp.string() + "'", err);
  fsync_parent_folder(path);
}

std::size_t remove_stale_temp_files(const std::filesystem::path& dir, bool recursive) {
  std::size_t removed = 0;
  std::error_code ec;
  const auto visit = [&](const std::filesystem::directory_entry& e) {
    const pid_t pid = temp_file_pid(e.path().filename().string());
    if (pid > 0 && e.is_regular_file(ec) && stale(pid) && std::filesystem::remove(e.path(), ec)) ++removed;
  };
  if (recursive) {
    for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
         !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
      visit(*it);
  } else {
    for (auto it = std::filesystem::directory_iterator(dir, ec); !ec && it != std::filesystem::directory_iterator();
         it.increment(ec))
      visit(*it);
  }
  return removed;
}

std::size_t remove_stale_temp_files_of(const std::filesystem::path& path) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  const std::string prefix = path.filename().string() + ".tmp.";
  std::size_t removed = 0;
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator(dir, ec); !ec && it != std::filesystem::directory_iterator();
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const pid_t pid = temp_file_pid(name);
    if (pid > 0 && it->is_regular_file(ec) && stale(pid) && std::filesystem::remove(it->path(), ec)) ++removed;
  }
  return removed;
}

AtomicOutputFile::AtomicOutputFile(std::filesystem::path path)
    : path_(std::move(path)), temp_(atomic_temp_path(path_)) {
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) fail(path_, "create '" + temp_.string() + "'", errno);
}

AtomicOutputFile::~AtomicOutputFile() {
  if (finished_) return;
  out_.close();
  ::unlink(temp_.c_str());
}

void AtomicOutputFile::commit() {
  if (finished_) throw std::logic_error("AtomicOutputFile::commit called twice for " + path_.string());
  finished_ = true;
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || out_.fail()) {
    // A stream stops writing at its first failed write(2), and nothing after it sets errno, so errno
    // still holds that write's reason (ENOSPC, EFBIG, EDQUOT, EIO).
    const int err = errno;
    ::unlink(temp_.c_str());
    fail(path_, "write to '" + temp_.string() + "' failed", err);
  }
  try {
    fsync_path(temp_, path_);
  } catch (...) {
    ::unlink(temp_.c_str());
    throw;
  }
  rename_over(temp_, path_);
}

}  // namespace demcp
