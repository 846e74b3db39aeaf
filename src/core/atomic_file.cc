#include "core/atomic_file.h"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <random>

#include "core/error.h"

namespace smart {
namespace {

namespace fs = std::filesystem;

const char* kindOf(const fs::file_status& s) {
  switch (s.type()) {
    case fs::file_type::directory:
      return "a folder";
    case fs::file_type::block:
    case fs::file_type::character:
      return "a device";
    case fs::file_type::fifo:
      return "a pipe";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

fs::path folderOf(const fs::path& p) { return p.has_parent_path() ? p.parent_path() : "."; }

std::string temporaryPrefix(const fs::path& target) {
  return "." + target.filename().string() + ".tmp";
}

// ".NAME.tmpPID-N" of a process that is gone: what a SIGKILL during a save leaves behind.
void removeStaleTemporaries(const fs::path& target) {
  const std::string prefix = temporaryPrefix(target);
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(folderOf(target), ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos) continue;
    char* end = nullptr;
    const long pid = std::strtol(rest.c_str(), &end, 10);
    if (end != rest.c_str() + dash || pid <= 0) continue;
    if (pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    std::error_code ignored;
    if (e.is_regular_file(ignored)) fs::remove(e.path(), ignored);
  }
}

fs::path writeTemporary(const fs::path& path, const fs::path& target,
                        const std::function<void(std::ostream&)>& write) {
  const fs::path dir = folderOf(target);
  std::error_code ec;
  fs::create_directories(dir, ec);
  removeStaleTemporaries(target);
  const fs::path tmp = dir / (temporaryPrefix(target) + std::to_string(::getpid()) + "-" +
                              std::to_string(std::random_device{}()));
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    require(out.good(), "cannot write " + path.string() + ": cannot create " + tmp.string());
    write(out);
    out.flush();
    require(out.good(), "cannot write " + path.string() + ": write failed");
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  return tmp;
}

void renameOnto(const fs::path& tmp, const fs::path& target, const fs::path& path) {
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw SmartError("cannot write " + path.string() + ": rename failed: " + ec.message());
  }
}

}  // namespace

fs::path outputTarget(const fs::path& path) {
  std::error_code ec;
  fs::path target = path;
  // A chain of links ends at the file they name (relative links from the link's folder).
  for (int hops = 0; fs::is_symlink(fs::symlink_status(target, ec)); ++hops) {
    require(hops < 40, path.string() + ": too many levels of symbolic links");
    const fs::path to = fs::read_symlink(target, ec);
    require(!ec, path.string() + ": cannot read the symbolic link: " + ec.message());
    target = to.is_absolute() ? to : folderOf(target) / to;
  }
  const fs::file_status s = fs::status(target, ec);
  if (fs::exists(s) && !fs::is_regular_file(s))
    throw SmartError(fmt::format("{}: {}{}, not a regular file: refusing to replace it",
                                 path.string(), target == path ? "is " : "links to ",
                                 target == path ? kindOf(s) : target.string() + ", " + kindOf(s)));
  return target;
}

void checkOutputFile(const fs::path& path, std::string_view what) {
  const std::string named =
      what.empty() ? path.string() : fmt::format("{} {}", what, path.string());
  require(!path.empty(), std::string(what) + ": empty path");
  fs::path target;
  try {
    target = outputTarget(path);
  } catch (const SmartError& e) {
    throw SmartError(what.empty() ? std::string(e.what()) : std::string(what) + " " + e.what());
  }
  // The nearest existing ancestor must be a writable folder (what is missing is made).
  fs::path dir = folderOf(target);
  std::error_code ec;
  while (!fs::exists(fs::status(dir, ec)) && dir.has_parent_path() && dir != dir.parent_path())
    dir = dir.parent_path();
  require(fs::is_directory(dir, ec), fmt::format("{}: {} is not a folder", named, dir.string()));
  require(::access(dir.c_str(), W_OK) == 0,
          fmt::format("{}: folder {} is not writable", named, dir.string()));
}

void checkOutputFolder(const fs::path& dir, std::string_view what) {
  const std::string named = what.empty() ? dir.string() : fmt::format("{} {}", what, dir.string());
  require(!dir.empty(), std::string(what) + ": empty path");
  std::error_code ec;
  const fs::file_status s = fs::status(dir, ec);
  if (fs::exists(s)) {
    require(fs::is_directory(s), fmt::format("{}: {}, expected a folder", named,
                                             fs::is_regular_file(s) ? "a file" : kindOf(s)));
    require(::access(dir.c_str(), W_OK) == 0, named + ": the folder is not writable");
    return;
  }
  checkOutputFile(dir, what);  // its parent must be writable
}

void writeFileAtomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  const fs::path target = outputTarget(path);
  renameOnto(writeTemporary(path, target, write), target, path);
}

void writeTextAtomically(const fs::path& path, std::string_view text) {
  writeFileAtomically(path, [&](std::ostream& out) { out.write(text.data(), text.size()); });
}

void writeFilesAtomically(const std::vector<std::pair<fs::path, std::string>>& files) {
  std::vector<fs::path> targets, temporaries;
  for (const auto& [path, content] : files) targets.push_back(outputTarget(path));
  try {
    for (size_t i = 0; i < files.size(); ++i)
      temporaries.push_back(writeTemporary(files[i].first, targets[i], [&](std::ostream& out) {
        out.write(files[i].second.data(), static_cast<std::streamsize>(files[i].second.size()));
      }));
  } catch (...) {
    std::error_code ec;
    for (const fs::path& t : temporaries) fs::remove(t, ec);
    throw;
  }
  for (size_t i = 0; i < files.size(); ++i) {
    try {
      renameOnto(temporaries[i], targets[i], files[i].first);
    } catch (...) {
      std::error_code ec;
      for (size_t j = i + 1; j < files.size(); ++j) fs::remove(temporaries[j], ec);
      throw;
    }
  }
}

}  // namespace smart
