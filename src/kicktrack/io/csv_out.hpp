#pragma once
// A fast buffered text writer for large CSV files: numbers are formatted into
// a memory buffer (format_fixed below, fmt for the rest) that is written in
// large blocks. Throws kt::OutputError when the disk refuses, and
// std::logic_error for a non-finite number (no output holds NaN or inf).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include <fmt/format.h>

namespace kt::io {

/// Writes v in fixed notation with `decimals` (0..9) digits after the point at
/// `out` and returns the end; the text is exactly fmt's "{:.<decimals>f}"
/// (the correctly rounded decimal of the binary value, "-" kept for negative
/// values that round to zero, "nan"/"inf" for non-finite values). Fast path:
/// s = v * 10^decimals is rounded to the nearest integer, which is the correct
/// rounding of the exact product unless s lies within its own rounding error
/// (|s| * 2^-52) of a half-way point; those rare values, and |s| >= 2e15,
/// go to fmt. `out` needs room for 32 characters when |v| < 9e15 (330 otherwise).
char* format_fixed(char* out, double v, int decimals);

namespace detail {

inline constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
inline constexpr std::uint32_t kPow10Int[] = {1u,      10u,      100u,      1000u,      10000u,
                                              100000u, 1000000u, 10000000u, 100000000u, 1000000000u};
inline constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/// fmt's "{:.<decimals>f}" (the rare values the fast path cannot decide, and non-finite ones).
char* format_fixed_fmt(char* out, double v, int decimals);

/// Writes f < 10^W as exactly W decimal digits (zero-padded) at `out`, W <= 9.
/// Even W = 4 or 6 by fixed-point multiplications (the method of James Anhalt's
/// "jeaiii" integer-to-text): y = f * ceil(2^32 / 10^(W-2)) holds f / 10^(W-2)
/// in its upper 32 bits and the rest as a 32-bit binary fraction; each further
/// pair of digits is the upper half of (fraction * 100). The excess from the
/// rounded-up constant, below f * 0.2704 / 2^32 < 6.3e-5 for W = 6 (9.4e-8 for
/// W = 4), grows 100-fold per pair: 6.3e-5, 6.3e-3, 0.63 against the
/// distances 1e-4, 1e-2, 1 from the exact value to the next integer, so no
/// pair is ever rounded up: the digits are exact.
template <int W>
inline void fraction_digits(char* out, std::uint32_t f) {
  static_assert(W >= 0 && W <= 9);
  constexpr std::uint64_t kLow32 = 0xFFFFFFFFULL;
  if constexpr (W == 0) {
    (void)out, (void)f;
  } else if constexpr (W % 2 == 1) {
    constexpr std::uint32_t kRest = kPow10Int[W - 1];
    *out = static_cast<char>('0' + f / kRest);
    fraction_digits<W - 1>(out + 1, f % kRest);
  } else if constexpr (W == 2) {
    std::memcpy(out, kDigitPairs + 2 * f, 2);
  } else if constexpr (W == 4) {
    std::uint64_t y = static_cast<std::uint64_t>(f) * 42949673ULL;  // ceil(2^32 / 100)
    std::memcpy(out, kDigitPairs + 2 * (y >> 32), 2);
    y = (y & kLow32) * 100;
    std::memcpy(out + 2, kDigitPairs + 2 * (y >> 32), 2);
  } else if constexpr (W == 6) {
    std::uint64_t y = static_cast<std::uint64_t>(f) * 429497ULL;  // ceil(2^32 / 10^4)
    std::memcpy(out, kDigitPairs + 2 * (y >> 32), 2);
    y = (y & kLow32) * 100;
    std::memcpy(out + 2, kDigitPairs + 2 * (y >> 32), 2);
    y = (y & kLow32) * 100;
    std::memcpy(out + 4, kDigitPairs + 2 * (y >> 32), 2);
  } else {  // 8
    fraction_digits<4>(out, f / 10000);
    fraction_digits<4>(out + 4, f % 10000);
  }
}

/// Writes u in decimal at out; returns the end. Small values (the common case) take the first branches.
inline char* unsigned_digits(char* out, std::uint64_t u) {
  if (u < 10) {
    *out = static_cast<char>('0' + u);
    return out + 1;
  }
  if (u < 100) {
    std::memcpy(out, kDigitPairs + 2 * u, 2);
    return out + 2;
  }
  int n = 3;
  for (std::uint64_t rest = u / 1000; rest; rest /= 10) ++n;
  char* const end = out + n;
  char* p = end;
  while (u >= 100) {
    const auto pair = static_cast<unsigned>(u % 100);
    u /= 100;
    p -= 2;
    std::memcpy(p, kDigitPairs + 2 * pair, 2);
  }
  if (u >= 10) {
    p -= 2;
    std::memcpy(p, kDigitPairs + 2 * u, 2);
  } else {
    *--p = static_cast<char>('0' + u);
  }
  return end;
}

/// format_fixed with the number of decimals D (0..9) known at compile time.
/// Adding and subtracting 1.5 * 2^52 rounds a double of magnitude below 2^51
/// to the nearest integer, ties to even (the default rounding mode), without
/// a call to nearbyint.
template <int D>
inline char* format_fixed_to(char* out, double v) {
  static_assert(D >= 0 && D <= 9);
  constexpr double kRoundingShift = 6755399441055744.0;
  constexpr double kFastLimit = 2e15;  // < 2^51
  const double s = v * kPow10[D];
  const double abs_s = std::fabs(s);
  if (!(abs_s < kFastLimit)) return format_fixed_fmt(out, v, D);  // huge, nan or inf
  const double r = (abs_s + kRoundingShift) - kRoundingShift;
  // |s - v 10^D| <= |s| 2^-53: the rounding of s is that of the exact product
  // unless s lies that close to a half-way point (or on one: fmt's tie rule).
  if (0.5 - std::fabs(abs_s - r) <= abs_s * 2.3e-16) [[unlikely]]
    return format_fixed_fmt(out, v, D);
  if (std::signbit(v)) *out++ = '-';
  const auto u = static_cast<std::uint64_t>(r);
  if constexpr (D == 0) {
    return unsigned_digits(out, u);
  } else {
    constexpr std::uint64_t kScale = kPow10Int[D];
    out = unsigned_digits(out, u / kScale);
    *out++ = '.';
    fraction_digits<D>(out, static_cast<std::uint32_t>(u % kScale));
    return out + D;
  }
}

}  // namespace detail

class TextFile {
 public:
  explicit TextFile(const std::filesystem::path& path);
  ~TextFile();
  TextFile(const TextFile&) = delete;
  TextFile& operator=(const TextFile&) = delete;

  template <typename... Args>
  void print(fmt::format_string<Args...> f, Args&&... args) {
    fmt::format_to(std::back_inserter(buf_), f, std::forward<Args>(args)...);
    if (buf_.size() > kBlock) flush();
  }
  void write(std::string_view s) {
    buf_.append(s.data(), s.data() + s.size());
    if (buf_.size() > kBlock) flush();
  }

  /// One CSV row of numbers in fixed notation, values[i] with the i-th of the
  /// decimals D... (format_fixed), separated by commas and ended by '\n':
  /// fixed_row<6, 5>({t, x}) writes "t with 6 decimals,x with 5\n".
  template <int... D>
  void fixed_row(const double (&values)[sizeof...(D)]) {
    constexpr std::size_t N = sizeof...(D);
    constexpr int decimals[N] = {D...};
    for (std::size_t i = 0; i < N; ++i)
      if (!(values[i] > -9e15 && values[i] < 9e15)) return slow_row(values, decimals, N);  // huge or not finite
    const std::size_t old = buf_.size();
    buf_.resize(old + N * 32);  // room for the row, formatted in place
    char* const start = buf_.data() + old;
    char* p = start;
    std::size_t i = 0;
    // one format_fixed_to<D> per value (unrolled at compile time), each followed by ',' (the last by '\n')
    ((p = detail::format_fixed_to<D>(p, values[i]), *p++ = ++i < N ? ',' : '\n'), ...);
    buf_.resize(old + static_cast<std::size_t>(p - start));
    if (buf_.size() > kBlock) flush();
  }

  /// Flushes and closes; throws if anything could not be written.
  void close();

 private:
  static constexpr std::size_t kBlock = 1u << 20;
  void flush();
  void slow_row(const double* values, const int* decimals, std::size_t n);
  std::filesystem::path path_;
  std::FILE* f_ = nullptr;
  fmt::memory_buffer buf_;
};

}  // namespace kt::io
