// SPDX-License-Identifier: MIT
// Write-to-temp-then-rename: readers see the old or the new content, never a mix, and no temporary
// file survives success or failure.
#include "demcp/io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <vector>

#include "demcp/util/error.hpp"

#include "io_test_util.hpp"

namespace demcp {
namespace {

using test::list_dir;
using test::read_file;
using test::ScratchDir;

TEST(WriteFileAtomically, ReplacesContentExactlyAndLeavesNoTemporaryFile) {
  ScratchDir dir;
  const auto path = dir / "summary.json";
  write_file_atomically(path, "first version, longer than the second\n");
  std::string bytes;
  for (int b = 0; b < 256; ++b) bytes += static_cast<char>(b);  // every byte value, NUL included
  write_file_atomically(path, bytes);
  EXPECT_EQ(read_file(path), bytes);
  EXPECT_EQ(list_dir(dir.path()), std::set<std::string>{"summary.json"});
}

TEST(WriteFileAtomically, MissingFolderThrowsNamingThePath) {
  ScratchDir dir;
  const auto path = dir / "no_such_folder" / "out.csv";
  try {
    write_file_atomically(path, "x");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(list_dir(dir.path()).empty());
}

TEST(AtomicOutputFile, CommitPublishesStreamedContent) {
  ScratchDir dir;
  const auto path = dir / "frame.vtu";
  write_file_atomically(path, "old");
  {
    AtomicOutputFile file(path);
    file.stream() << "new content " << 42;
    // Until commit, readers still see the old file; the new bytes sit in the temporary file.
    EXPECT_EQ(read_file(path), "old");
    EXPECT_TRUE(std::filesystem::exists(file.temp_path()));
    file.commit();
  }
  EXPECT_EQ(read_file(path), "new content 42");
  EXPECT_EQ(list_dir(dir.path()), std::set<std::string>{"frame.vtu"});
}

TEST(AtomicOutputFile, DestroyedWithoutCommitKeepsOldContent) {
  ScratchDir dir;
  const auto path = dir / "checkpoint.bin";
  write_file_atomically(path, "old");
  try {
    AtomicOutputFile file(path);
    file.stream() << "half of the new";
    throw std::runtime_error("simulated failure while writing");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read_file(path), "old");
  EXPECT_EQ(list_dir(dir.path()), std::set<std::string>{"checkpoint.bin"});
}

TEST(AtomicOutputFile, FailedWriteMakesCommitThrowAndKeepsOldContent) {
  ScratchDir dir;
  const auto path = dir / "stress_strain.csv";
  write_file_atomically(path, "old");
  AtomicOutputFile file(path);
  file.stream() << "new";
  file.stream().setstate(std::ios::badbit);  // what a full disk does to an ofstream
  EXPECT_THROW(file.commit(), std::runtime_error);
  EXPECT_EQ(read_file(path), "old");
  EXPECT_EQ(list_dir(dir.path()), std::set<std::string>{"stress_strain.csv"});
}

TEST(AtomicOutputFile, FailedRenameThrowsNamingThePathAndKeepsOldContent) {
  ScratchDir dir;
  // rename(2) cannot replace a non-empty folder by a file: a real failure at the last step.
  const auto path = dir / "vtk";
  std::filesystem::create_directories(path);
  write_file_atomically(path / "keep.vtu", "old");
  AtomicOutputFile file(path);
  file.stream() << "new";
  try {
    file.commit();
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_file(path / "keep.vtu"), "old");
  EXPECT_EQ(list_dir(dir.path()), std::set<std::string>{"vtk"});
}

TEST(WriteNewFileAtomically, NeverReplacesAnExistingFile) {
  ScratchDir dir;
  const auto path = dir / "fit.json";
  write_new_file_atomically(path, "first");
  EXPECT_EQ(read_file(path), "first");
  EXPECT_THROW(write_new_file_atomically(path, "second"), InputError);
  EXPECT_EQ(read_file(path), "first");
  EXPECT_EQ(list_dir(dir.path()), std::set<std::string>{"fit.json"});
}

// The pid of a process that has exited and been reaped: no longer alive.
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

TEST(RemoveStaleTempFiles, RemovesThoseOfDeadProcessesOnly) {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "checkpoint");
  const std::string dead = std::to_string(dead_pid()), own = std::to_string(::getpid());
  const std::string alive = std::to_string(::getppid());
  for (const std::string& name : std::vector<std::string>{"a.csv.tmp." + dead, "b.json.tmp." + own,
                                                          "c.json.tmp." + alive, "d.tmp.txt", "e.tmp.", "f.tmp.12x",
                                                          "checkpoint/g.bin.tmp." + dead})
    std::ofstream(dir / name) << "x";
  EXPECT_EQ(remove_stale_temp_files(dir.path(), false), 2u);
  EXPECT_EQ(list_dir(dir.path()),
            (std::set<std::string>{"c.json.tmp." + alive, "d.tmp.txt", "e.tmp.", "f.tmp.12x", "checkpoint"}));
  EXPECT_TRUE(std::filesystem::exists(dir / ("checkpoint/g.bin.tmp." + dead)));
  EXPECT_EQ(remove_stale_temp_files(dir.path(), true), 1u);
  EXPECT_TRUE(list_dir(dir / "checkpoint").empty());
}

TEST(RemoveStaleTempFiles, OfOneOutputLeavesOtherFilesAlone) {
  ScratchDir dir;
  const std::string dead = std::to_string(dead_pid());
  for (const std::string& name : {"out.vtu.tmp." + dead, "other.vtu.tmp." + dead}) std::ofstream(dir / name) << "x";
  EXPECT_EQ(remove_stale_temp_files_of(dir / "out.vtu"), 1u);
  EXPECT_EQ(list_dir(dir.path()), std::set<std::string>{"other.vtu.tmp." + dead});
}

}  // namespace
}  // namespace demcp
