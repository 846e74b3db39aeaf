#include "sim/mujoco_errors.h"

#include <mujoco/mujoco.h>

#include <mutex>

#include "core/error.h"

namespace smart {
namespace {

std::mutex g_warnings_mutex;
std::vector<std::string> g_warnings;

void throwMujocoError(const char* message) { throw SmartError(std::string("MuJoCo: ") + message); }

void recordMujocoWarning(const char* message) {
  std::lock_guard<std::mutex> lock(g_warnings_mutex);
  if (g_warnings.size() < 100) g_warnings.emplace_back(message);
}

}  // namespace

void installMujocoErrorHooks() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throwMujocoError;
    mju_user_warning = recordMujocoWarning;
  });
}

std::vector<std::string> takeMujocoWarnings() {
  std::lock_guard<std::mutex> lock(g_warnings_mutex);
  std::vector<std::string> out;
  out.swap(g_warnings);
  return out;
}

}  // namespace smart
