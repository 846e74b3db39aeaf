// Local parts: `smart eval ... --jobs N` runs the evaluation as parts in child processes of this
// same binary (each its own EGL context), at most N at a time, and merges them; `smart sweep`
// runs its items so.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace smart::cli {

// The command line smart was started with (main sets it), for the children.
void setCommandLine(int argc, char** argv);
const std::vector<std::string>& commandLine();

// `args` without every occurrence of the options named (as "--out X" or "--out=X").
std::vector<std::string> withoutOptions(const std::vector<std::string>& args,
                                        const std::vector<std::string>& names);

// A child process of this same binary: its arguments (argv[0] included), the file its stdout
// and stderr go to, its name in progress lines and errors.
struct ChildRun {
  std::vector<std::string> args;
  std::filesystem::path log;
  std::string name;
};

// A child that failed: its index in the list run, and the last line of its log (its error).
struct ChildFailure {
  size_t index = 0;
  std::string last_log_line;
};

// Runs the children, at most `jobs` at a time, a line on stderr as each ends ("[what i/n] name
// done"). Returns the children that failed, in the order they ended.
std::vector<ChildFailure> runChildren(const std::vector<ChildRun>& children, int jobs,
                                      const std::string& what);

// "name (last line of its log); ..." of the failures, for an error message.
std::string describeFailures(const std::vector<ChildRun>& children,
                             const std::vector<ChildFailure>& failures);

// Runs `/proc/self/exe args... --shard K/P --out parts_dir/K` for K = 0..P-1, at most `jobs` at a
// time, each child's stdout and stderr in parts_dir/K.log, a line on stderr as each ends. Throws
// SmartError naming every part that failed, with the last line of its log.
void runLocalParts(const std::vector<std::string>& args, int parts, int jobs,
                   const std::filesystem::path& parts_dir);

}  // namespace smart::cli
