#pragma once
// Whether this test executable runs under a sanitizer (the asan stage, the TSan build).
// Tests that repeat one check over thousands of random inputs take fewer there: each input
// runs 5-15x slower and goes down the same paths, and the release stage runs the full count.

namespace overcoat::test {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kSanitizedBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif
#else
inline constexpr bool kSanitizedBuild = false;
#endif

// `count` in a release build, a tenth of it (at least 1) under a sanitizer.
inline constexpr int sanitizedCount(int count) { return kSanitizedBuild ? (count + 9) / 10 : count; }

}  // namespace overcoat::test
