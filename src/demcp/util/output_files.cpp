// SPDX-License-Identifier: MIT
#include "demcp/util/output_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "demcp/util/error.hpp"

namespace demcp {

namespace fs = std::filesystem;

std::string run_name_problem(const std::string& name) {
  if (name.empty()) return "the name is empty";
  if (name == "." || name == "..") return "'" + name + "' names no folder of its own";
  for (const char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '/') return "the name holds a path separator '/'";
    if (c < 0x20 || c == 0x7f) return "the name holds a control character (code " + std::to_string(c) + ")";
  }
  return {};
}

namespace {

enum class Claim { taken, busy };

// mkdir then the exclusive claim file: `busy` when another process holds `dir` (or, unless
// `reuse_empty`, when `dir` exists at all).
Claim try_claim(const fs::path& dir, const std::string& claim_file, bool reuse_empty) {
  if (::mkdir(dir.c_str(), 0777) != 0) {
    const int err = errno;
    if (err != EEXIST)
      throw InputError("cannot create the output folder '" + dir.string() + "': " + std::strerror(err));
    if (!reuse_empty) return Claim::busy;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw InputError("output folder '" + dir.string() + "' exists and is not a folder");
    if (!fs::is_empty(dir, ec)) return Claim::busy;
  }
  const int fd = ::open((dir / claim_file).c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int err = errno;
    if (err == EEXIST) return Claim::busy;
    throw InputError("cannot write in the output folder '" + dir.string() + "': " + std::strerror(err));
  }
  ::close(fd);
  return Claim::taken;
}

}  // namespace

fs::path claim_output_folder(const fs::path& dir, const std::string& claim_file, bool numbered) {
  if (dir.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(dir.parent_path(), ec);
    if (ec) throw InputError("cannot create the output folder '" + dir.string() + "' (its parent '" +
                       dir.parent_path().string() + "'): " + ec.message());
  }
  if (!numbered) {
    if (try_claim(dir, claim_file, true) == Claim::taken) return dir;
    throw InputError("output folder '" + dir.string() +
                     "' already holds files (or another run claimed it just now); choose a new folder or remove it");
  }
  if (try_claim(dir, claim_file, false) == Claim::taken) return dir;
  for (int k = 2;; ++k) {
    fs::path candidate = dir;
    candidate += "-";
    candidate += std::to_string(k);
    if (try_claim(candidate, claim_file, false) == Claim::taken) return candidate;
  }
}

void check_output_file(const fs::path& out, const std::vector<fs::path>& inputs, bool force, const std::string& what) {
  std::error_code ec;
  for (const fs::path& in : inputs)
    if (fs::equivalent(out, in, ec))
      throw InputError(what + " '" + out.string() + "' is the input '" + in.string() +
                       "'; the result never replaces its input: choose another file");
  if (!force && fs::exists(fs::symlink_status(out, ec)))
    throw InputError(what + " '" + out.string() + "' already exists; an earlier result is never replaced: choose " +
                     "another output, remove it, or give --force to replace it");
}

}  // namespace demcp
