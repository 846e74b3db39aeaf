// Atomic file output: content goes to a temporary file beside the target, then rename(2) replaces
// the target, so a reader never sees a half-written file and a failure leaves the old one intact.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace smart {

// Where a write to path lands: path itself, or, when path is a symlink, the file it points to
// (a write goes through the link; the link stays). Throws SmartError naming path when what is
// there is not a regular file (a folder, a device such as /dev/null, a socket or a pipe): it is
// never replaced.
std::filesystem::path outputTarget(const std::filesystem::path& path);

// The checks a write to path will make, made before the work that produces the content: the
// target is a regular file or absent, and its folder exists (or can be made) and is writable.
// what names the output in the message ("--log").
void checkOutputFile(const std::filesystem::path& path, std::string_view what);
// The same for a folder outputs go into: absent (it is made) or a writable folder.
void checkOutputFolder(const std::filesystem::path& dir, std::string_view what);

// Calls write(stream) on a temporary file next to the target (outputTarget(path)), flushes it and
// renames it onto the target. Throws SmartError naming path when the file cannot be written; the
// temporary is removed. Temporaries of the same target left by a process that no longer runs (a
// SIGKILL during a save) are removed first.
void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write);

void writeTextAtomically(const std::filesystem::path& path, std::string_view text);

// All or nothing: every target is checked and every content written to its temporary before the
// first rename, so a bad target (a folder where a file should go) leaves all of them as they were.
void writeFilesAtomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

}  // namespace smart
