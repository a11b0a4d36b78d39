#pragma once
// Low-level scanning of recording text: lines, blank / '#' comment lines, and
// delimited rows of numbers parsed with std::from_chars (no allocation per
// field). Shared by the CSV readers; hot paths are inline.
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace kt::io::detail {

/// End of the line that starts at p: the first '\n' or '\r', or `end`.
inline const char* line_end(const char* p, const char* end) {
  const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
  const char* e = nl ? static_cast<const char*>(nl) : end;
  while (e > p && e[-1] == '\r') --e;
  return e;
}

/// Start of the line after the one starting at p.
inline const char* next_line(const char* p, const char* end) {
  const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
  return nl ? static_cast<const char*>(nl) + 1 : end;
}

/// The text without a leading UTF-8 byte-order mark, and with old Mac line
/// ends (CR only, no LF anywhere) turned into LF in `storage` (only then is
/// the text copied). CRLF needs nothing: line_end() drops the CR.
std::string_view normalize_line_ends(std::string_view text, std::string& storage);

/// True for a line holding only blanks, or whose first non-blank is '#'.
bool is_blank_or_comment(std::string_view line);

/// A position in the text: `p` is the start of line number `line` (1-based).
struct Cursor {
  const char* p;
  const char* end;
  std::size_t line;
};

/// Moves `c` forward to the next line that is not blank or a comment.
/// Returns false when the text ends first.
bool skip_to_content(Cursor& c);

/// The 1-based line of the `row`-th (0-based) content line at or after
/// `first` (content = not blank or comment). Used to name lines in errors
/// found after parsing.
std::size_t line_of_row(Cursor first, std::size_t row);

/// Total number of '\n' in the text.
std::size_t count_lines(std::string_view text);

/// A row count to reserve vectors for, without a pass over the whole text:
/// exact (count_lines + 1) below 1 MB; above, the text's size over the mean
/// length of its first 1024 lines, plus 20 % (rows later in a recording are
/// rarely shorter than the first: the time stamps gain digits). Reserving more
/// costs address space only (untouched pages are never faulted in); a short
/// estimate only means one reallocation.
std::size_t estimate_rows(std::string_view text);

/// A field for a message: quoted, shortened to 40 characters.
std::string quote(std::string_view field);

/// Throws kt::InputError at file:line.
[[noreturn]] void fail_at(const std::string& source, std::size_t line, const std::string& what);

/// How the fields of a table are separated.
struct Dialect {
  char sep = ',';              ///< ',', ';', '\t', or ' ' meaning any run of blanks
  bool decimal_comma = false;  ///< "9,81" means 9.81 (never with sep ',')
  bool whitespace() const { return sep == ' '; }
};

std::string describe(const Dialect& d);  ///< "comma-separated", "whitespace-separated, decimal comma"...

/// True when the 8 bytes of `w` (little-endian, as loaded) are all ASCII digits.
inline bool eight_digits(std::uint64_t w) {
  return (w & 0xF0F0F0F0F0F0F0F0ULL) == 0x3030303030303030ULL &&
         ((w + 0x0606060606060606ULL) & 0xF0F0F0F0F0F0F0F0ULL) == 0x3030303030303030ULL;
}

/// The value of 8 ASCII digits loaded little-endian (first digit in the low byte):
/// pairs, then quadruples, then the whole, by multiplications (Lemire's SWAR method).
inline std::uint32_t eight_digits_value(std::uint64_t w) {
  w -= 0x3030303030303030ULL;
  w = (w * 10) + (w >> 8);  // each even byte: 10 * d_i + d_{i+1}
  w = (((w & 0x000000FF000000FFULL) * (100 + (1000000ULL << 32))) +
       (((w >> 16) & 0x000000FF000000FFULL) * (1 + (10000ULL << 32)))) >>
      32;
  return static_cast<std::uint32_t>(w);
}

/// Appends the digits at p to m. While 8 bytes are readable: a word of 8 bytes at
/// a time, its leading digits found by one bit test per byte and converted by
/// eight_digits_value after padding them on the left with '0' characters (so a
/// run of 1-8 digits costs one step, not one multiply-add per digit); the last
/// few bytes of the text one by one.
inline const char* accumulate_digits(const char* p, const char* end, unsigned long long& m) {
  static constexpr unsigned long long kPow10u[] = {1ULL,      10ULL,      100ULL,      1000ULL,     10000ULL,
                                                   100000ULL, 1000000ULL, 10000000ULL, 100000000ULL};
  while (end - p >= 8) {
    std::uint64_t w;
    std::memcpy(&w, p, 8);
    // Per byte of x = w ^ '0': a digit is 0..9, so it has a clear high nibble and x + 6 < 16.
    // A carry out of a non-digit byte can only corrupt the bytes after it: the first
    // non-digit (the lowest flagged byte) is always found correctly.
    const std::uint64_t x = w ^ 0x3030303030303030ULL;
    const std::uint64_t non_digit = (x & 0xF0F0F0F0F0F0F0F0ULL) | ((x + 0x0606060606060606ULL) & 0x1010101010101010ULL);
    if (non_digit == 0) {
      m = m * 100000000ULL + eight_digits_value(w);
      p += 8;
      continue;
    }
    const int n = __builtin_ctzll(non_digit) / 8;  // leading digits in this word, 0..7
    if (n > 0) {
      const int pad = 8 * (8 - n);  // bits of '0' characters in front of the n digits
      const std::uint64_t padded = (w << pad) | (0x3030303030303030ULL >> (64 - pad));
      m = m * kPow10u[n] + eight_digits_value(padded);
    }
    return p + n;
  }
  while (p < end && static_cast<unsigned>(*p - '0') < 10u) m = m * 10 + static_cast<unsigned>(*p++ - '0');
  return p;
}

/// The fast path of parse_number for the common "[-]ddd[.ddd]" (no exponent,
/// at most 19 digits, at most 22 after the point): the digits as an integer m
/// and v = m / 10^f, which is exactly what std::from_chars returns (both are
/// correctly rounded: m <= 2^53 and 10^f are exact doubles, and IEEE division
/// rounds correctly; Clinger 1990). Returns the end, or nullptr to fall back.
/// The bytes of w (little-endian, the first character in the low byte) that are
/// not ASCII digits, flagged in bit 7 of their byte or below: zero when all 8 are
/// digits, and the lowest flagged byte is always the first non-digit. Per byte of
/// x = w ^ '0', a digit is 0..9: a clear high nibble and x + 6 < 16; a carry out
/// of a non-digit byte can only corrupt the bytes after it.
inline std::uint64_t non_digit_bytes(std::uint64_t w) {
  const std::uint64_t x = w ^ 0x3030303030303030ULL;
  return (x & 0xF0F0F0F0F0F0F0F0ULL) | ((x + 0x0606060606060606ULL) & 0x1010101010101010ULL);
}

/// The value of the first n (0..7) digits of the word w: padded on the left with '0' characters.
inline std::uint32_t leading_digits_value(std::uint64_t w, int n) {
  if (n == 0) return 0;
  const int pad = 8 * (8 - n);
  return eight_digits_value((w << pad) | (0x3030303030303030ULL >> (64 - pad)));
}

inline constexpr double kExactPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                         1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/// parse_plain_decimal for the commonest shape, "[-]I.F" with 0-7 digits in I and
/// in F (not both none), when at least 17 bytes can be read: one 8-byte word for
/// the integer digits, one for the fraction's, each converted in one step. Returns
/// nullptr (nothing consumed) for any other text; the value is the same m / 10^f.
inline const char* parse_short_decimal(const char* q, const char* end, double& v) {
  static constexpr std::uint32_t kPow10u[] = {1u, 10u, 100u, 1000u, 10000u, 100000u, 1000000u, 10000000u};
  if (end - q < 17) return nullptr;
  const bool negative = *q == '-';
  const char* p = q + negative;
  std::uint64_t w;
  std::memcpy(&w, p, 8);
  const std::uint64_t nd_int = non_digit_bytes(w);
  if (nd_int == 0) return nullptr;  // 8 or more integer digits
  const int n_int = __builtin_ctzll(nd_int) / 8;
  if (p[n_int] != '.') return nullptr;
  const char* const frac = p + n_int + 1;
  std::uint64_t f;
  std::memcpy(&f, frac, 8);
  const std::uint64_t nd_frac = non_digit_bytes(f);
  if (nd_frac == 0) return nullptr;  // 8 or more fraction digits
  const int n_frac = __builtin_ctzll(nd_frac) / 8;
  const char* const after = frac + n_frac;
  if ((n_int | n_frac) == 0 || *after == 'e' || *after == 'E') return nullptr;
  // at most 14 digits: m < 10^14 < 2^53, exact
  const std::uint64_t m =
      static_cast<std::uint64_t>(leading_digits_value(w, n_int)) * kPow10u[n_frac] + leading_digits_value(f, n_frac);
  const double x = static_cast<double>(m) / kExactPow10[n_frac];
  v = negative ? -x : x;
  return after;
}

inline const char* parse_plain_decimal(const char* q, const char* end, double& v) {
  if (const char* fast = parse_short_decimal(q, end, v)) return fast;
  const double* const kPow10 = kExactPow10;
  const char* p = q;
  const bool negative = p < end && *p == '-';
  if (negative) ++p;
  unsigned long long m = 0;
  const char* const digits_start = p;
  p = accumulate_digits(p, end, m);
  std::ptrdiff_t n_digits = p - digits_start;
  std::ptrdiff_t n_frac = 0;
  if (p < end && *p == '.') {
    const char* const frac_start = ++p;
    p = accumulate_digits(p, end, m);
    n_frac = p - frac_start;
    n_digits += n_frac;
  }
  if (n_digits == 0 || n_digits > 19 || n_frac > 22 || m > (1ull << 53)) return nullptr;
  if (p < end && (*p == 'e' || *p == 'E')) return nullptr;
  const double x = static_cast<double>(m) / kPow10[n_frac];
  v = negative ? -x : x;
  return p;
}

/// Parses a number at [q, end) (optional '+', then std::from_chars general
/// format; with decimal_comma the first ',' is read as '.'). Returns the end
/// of the number or nullptr when there is none.
inline const char* parse_number(const char* q, const char* end, bool decimal_comma, double& v) {
  if (q < end && *q == '+') ++q;
  if (!decimal_comma) {
    if (const char* fast = parse_plain_decimal(q, end, v)) return fast;
    const auto [ptr, ec] = std::from_chars(q, end, v);
    if (ec == std::errc::result_out_of_range) {
      v = HUGE_VAL;  // reported as not finite
      return ptr;
    }
    return ec == std::errc() ? ptr : nullptr;
  }
  char buf[64];
  std::size_t n = 0;
  const char* r = q;
  bool comma_used = false;
  while (r < end && n < sizeof buf) {
    const char ch = *r;
    if (ch == ',' && !comma_used) {
      buf[n++] = '.';
      comma_used = true;
    } else if ((ch >= '0' && ch <= '9') || ch == '-' || ch == '.' || ch == 'e' || ch == 'E' || ch == '+' ||
               std::isalpha(static_cast<unsigned char>(ch))) {
      buf[n++] = ch;
    } else {
      break;
    }
    ++r;
  }
  const auto [ptr, ec] = std::from_chars(buf, buf + n, v);
  if (ec == std::errc::result_out_of_range) v = HUGE_VAL;
  else if (ec != std::errc()) return nullptr;
  return q + (ptr - buf);
}

/// The fast path of parse_row for a row of plain decimals (parse_plain_decimal)
/// separated by exactly `sep` (not blanks), no padding, ended by '\n' or the
/// end of the text, with exactly n_columns fields: field i goes to
/// out[slot_of_field[i]] (skipped when < 0). Returns the start of the next
/// line, or nullptr for any other row (the caller then parses it with
/// parse_row, which also explains what is wrong with it); `out` may then be
/// partly written.
inline const char* parse_plain_row(const char* p, const char* end, char sep, const int* slot_of_field,
                                   std::size_t n_columns, double* out) {
  for (std::size_t f = 0; f < n_columns; ++f) {
    const int slot = slot_of_field[f];
    if (slot >= 0) {
      double v;
      p = parse_plain_decimal(p, end, v);
      if (p == nullptr) return nullptr;
      out[slot] = v;
    } else {
      while (p < end && *p != sep && *p != '\n' && *p != '\r') ++p;
    }
    if (p >= end) return f + 1 == n_columns ? p : nullptr;
    if (*p != (f + 1 == n_columns ? '\n' : sep)) return nullptr;
    ++p;
  }
  return p;
}

/// Throws the error for a bad field `field` (1-based) of the row at line `line`
/// starting at `row_start` (cold path: finds the field text for the message).
[[noreturn]] void fail_field(const std::string& source, std::size_t line, const char* row_start, const char* end,
                             const Dialect& d, std::size_t field, bool not_finite);

inline bool is_blank(char ch) { return ch == ' ' || ch == '\t'; }

/// A blank that pads a field (not the separator itself, unless fields are blank-separated).
inline bool is_padding(char ch, const Dialect& d) { return is_blank(ch) && (d.whitespace() || ch != d.sep); }

/// Parses the delimited row starting at `p`. Field i (0-based) goes to
/// out[slot_of_field[i]] when i < n_slots and that slot is >= 0; other
/// fields are skipped unread. Throws kt::InputError for a used field that is
/// not a finite number. Returns the number of fields; `p` moves to the next line.
inline std::size_t parse_row(const char*& p, const char* end, const Dialect& d, const int* slot_of_field,
                             std::size_t n_slots, double* out, const std::string& source, std::size_t line) {
  const char* const row_start = p;
  const char sep = d.sep;
  const bool ws = d.whitespace();
  const char* q = p;
  std::size_t field = 0;
  while (q < end && is_padding(*q, d)) ++q;
  for (;;) {
    const int slot = field < n_slots ? slot_of_field[field] : -1;
    if (slot >= 0) {
      double v;
      const char* after = parse_number(q, end, d.decimal_comma, v);
      if (after == nullptr) fail_field(source, line, row_start, end, d, field + 1, false);
      if (!std::isfinite(v)) fail_field(source, line, row_start, end, d, field + 1, true);
      out[slot] = v;
      q = after;
      const char* before_blanks = q;
      while (q < end && is_padding(*q, d)) ++q;
      // the number must be followed by a separator or the end of the line
      const bool at_eol = q >= end || *q == '\n' || *q == '\r';
      if (!at_eol && (ws ? q == before_blanks : *q != sep))
        fail_field(source, line, row_start, end, d, field + 1, false);
    } else {
      while (q < end && *q != sep && *q != '\n' && *q != '\r' && !(ws && is_blank(*q))) ++q;
      while (q < end && is_padding(*q, d)) ++q;
    }
    ++field;
    if (q >= end || *q == '\n' || *q == '\r') break;
    if (!ws) {
      ++q;  // the separator
      while (q < end && is_padding(*q, d)) ++q;
    }
  }
  while (q < end && *q == '\r') ++q;
  if (q < end && *q == '\n') ++q;
  p = q;
  return field;
}

}  // namespace kt::io::detail
