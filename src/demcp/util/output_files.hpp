// SPDX-License-Identifier: MIT
// Where a command's outputs may go: a run's name stays inside results/, a run claims its folder
// atomically (two runs started together never share one), and a command's result never replaces
// its own input or, without --force, an earlier result.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace demcp {

// Why `name` cannot be the folder results/<name>/ (empty when it can): it is empty, "." or "..",
// holds a path separator or a control character.
std::string run_name_problem(const std::string& name);

// Claims `dir` for a new run against any other demcp started at the same time: creates its parents,
// then `dir` itself (mkdir fails if it exists), then `claim_file` in it exclusively (O_EXCL), which
// the run then replaces with its content. An explicit `dir` (--out) may exist if it is an empty
// folder; one that holds files, or whose claim another run won, is an InputError. `numbered`
// (results/<name>): a taken `dir` is never used, the first free of <dir>-2, <dir>-3, ... is.
// Returns the folder claimed.
std::filesystem::path claim_output_folder(const std::filesystem::path& dir, const std::string& claim_file,
                                          bool numbered);

// Throws InputError when `out` is one of `inputs` (the same file, however spelt: compared by device
// and inode) or, unless `force`, when `out` already exists. `what` names the option that chose `out`.
void check_output_file(const std::filesystem::path& out, const std::vector<std::filesystem::path>& inputs,
                       bool force, const std::string& what);

}  // namespace demcp
