// ParamVisitor: one walk over a parameter struct's keys (name, meaning, range) that reads it from
// JSON, writes it to JSON or describes it; each stage's struct is walked by one visitParams.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

namespace smart {

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

class ParamVisitor {
 public:
  virtual ~ParamVisitor() = default;
  // A number within [lo, hi]; a double whose hi is kUnbounded may be "inf" (never).
  virtual void number(const char* key, double& v, const char* what, double lo, double hi) = 0;
  virtual void integer(const char* key, int& v, const char* what, int lo, int hi) = 0;
  virtual void count(const char* key, uint64_t& v, const char* what) = 0;
  virtual void flag(const char* key, bool& v, const char* what) = 0;
  // Text; with `choices`, one of them.
  virtual void text(const char* key, std::string& v, const char* what,
                    std::initializer_list<const char*> choices = {}) = 0;
  virtual void numbers(const char* key, std::vector<double>& v, const char* what, double lo,
                       double hi) = 0;
  // A nested section, walked between enter() and leave().
  virtual void enter(const char* key, const char* what) = 0;
  virtual void leave() = 0;
};

}  // namespace smart
