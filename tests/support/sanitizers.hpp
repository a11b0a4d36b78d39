#pragma once
// Whether the tests were built with AddressSanitizer (the asan preset): a test
// that limits the address space cannot run under it, since ASan reserves its
// shadow memory at start.

namespace kt::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

}  // namespace kt::test
