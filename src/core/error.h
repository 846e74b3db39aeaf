// SmartError: the one exception type that library code throws for bad input or a failed resource.
// Its message is a single line naming the file, field or value and what was expected.
#pragma once

#include <stdexcept>
#include <string>

namespace smart {

class SmartError : public std::runtime_error {
 public:
  explicit SmartError(const std::string& message) : std::runtime_error(message) {}
};

// Throws SmartError(message) unless condition holds.
void require(bool condition, const std::string& message);

}  // namespace smart
