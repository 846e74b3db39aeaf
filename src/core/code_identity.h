// The identity of the running code: a hash of this process's own executable, so that results
// made by two different builds (partial evaluation results, say) are never mixed.
#pragma once

#include <string>
#include <string_view>

namespace smart {

// "fnv1a64:<16 hex digits>" of bytes: the identity of a file's content (a figure a part holds).
std::string contentHash(std::string_view bytes);

// "fnv1a64:<16 hex digits>" of /proc/self/exe's bytes, computed once; "unknown" when the
// executable cannot be read.
const std::string& codeIdentity();

}  // namespace smart
