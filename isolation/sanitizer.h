// Whether this code is built with AddressSanitizer (g++ defines __SANITIZE_ADDRESS__, clang
// answers __has_feature). Under ASan a process reserves terabytes of address space up front,
// so no address-space limit can be set on it, and a failed allocation ends the process with
// ASan's report (exit status 1) instead of reaching the new-handler.
#pragma once

namespace shadecheck::isolation {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizerBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizerBuild = true;
#else
inline constexpr bool kAddressSanitizerBuild = false;
#endif
#else
inline constexpr bool kAddressSanitizerBuild = false;
#endif

}  // namespace shadecheck::isolation
