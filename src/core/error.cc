#include "core/error.h"

namespace smart {

void require(bool condition, const std::string& message) {
  if (!condition) throw SmartError(message);
}

}  // namespace smart
