#pragma once
// Invariant checks that print both operands (STYLE.md tier 1, after pbrt's CHECK_EQ).
// They guard programming errors, not user input: user input gets typed errors.

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace overcoat::detail {
template <typename A, typename B>
[[noreturn]] void checkFailed(const char* expr, const A& a, const B& b, const char* file, int line) {
  std::ostringstream os;
  os << file << ":" << line << ": check failed: " << expr << " (" << a << " vs " << b << ")";
  std::fprintf(stderr, "%s\n", os.str().c_str());
  std::abort();
}
}  // namespace overcoat::detail

#define OVERCOAT_CHECK(cond)                                                        \
  do {                                                                              \
    if (!(cond)) {                                                                  \
      std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                 \
    }                                                                               \
  } while (0)

#define OVERCOAT_CHECK_OP(a, op, b)                                                         \
  do {                                                                                      \
    const auto& va_ = (a);                                                                  \
    const auto& vb_ = (b);                                                                  \
    if (!(va_ op vb_))                                                                      \
      ::overcoat::detail::checkFailed(#a " " #op " " #b, va_, vb_, __FILE__, __LINE__);     \
  } while (0)

#define OVERCOAT_CHECK_EQ(a, b) OVERCOAT_CHECK_OP(a, ==, b)
#define OVERCOAT_CHECK_LT(a, b) OVERCOAT_CHECK_OP(a, <, b)
#define OVERCOAT_CHECK_LE(a, b) OVERCOAT_CHECK_OP(a, <=, b)
