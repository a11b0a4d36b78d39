#include "kicktrack/io/text_scan.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "kicktrack/core/error.hpp"

namespace kt::io::detail {

std::string_view normalize_line_ends(std::string_view text, std::string& storage) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  if (text.find('\n') != std::string_view::npos || text.find('\r') == std::string_view::npos) return text;
  storage.assign(text);
  for (char& c : storage)
    if (c == '\r') c = '\n';
  return storage;
}

bool is_blank_or_comment(std::string_view line) {
  for (const char ch : line) {
    if (ch == ' ' || ch == '\t' || ch == '\r') continue;
    return ch == '#';
  }
  return true;
}

bool skip_to_content(Cursor& c) {
  while (c.p < c.end) {
    const char* e = line_end(c.p, c.end);
    if (!is_blank_or_comment({c.p, static_cast<std::size_t>(e - c.p)})) return true;
    c.p = next_line(c.p, c.end);
    ++c.line;
  }
  return false;
}

std::size_t line_of_row(Cursor first, std::size_t row) {
  Cursor c = first;
  for (std::size_t i = 0;; ++i) {
    if (!skip_to_content(c)) return c.line;
    if (i == row) return c.line;
    c.p = next_line(c.p, c.end);
    ++c.line;
  }
}

std::size_t count_lines(std::string_view text) {
  // Eight bytes at a time: a byte of x = word ^ "\n\n..." is zero exactly where the
  // word holds '\n'; ((x & 0x7F..) + 0x7F..) | x has its high bit clear exactly
  // at the zero bytes (no carries cross bytes), and the multiply sums those bits.
  constexpr std::uint64_t kNewlines = 0x0A0A0A0A0A0A0A0AULL, kLow7 = 0x7F7F7F7F7F7F7F7FULL;
  constexpr std::uint64_t kOnes = 0x0101010101010101ULL;
  const char* p = text.data();
  const char* const end = p + text.size();
  std::size_t n = 0;
  for (; end - p >= 8; p += 8) {
    std::uint64_t w;
    std::memcpy(&w, p, 8);
    const std::uint64_t x = w ^ kNewlines;
    const std::uint64_t zero_high_bits = ~(((x & kLow7) + kLow7) | x) & ~kLow7;
    n += static_cast<std::size_t>(((zero_high_bits >> 7) * kOnes) >> 56);
  }
  for (; p < end; ++p) n += *p == '\n';
  return n;
}

std::size_t estimate_rows(std::string_view text) {
  constexpr std::size_t kExactBelow = 1u << 20, kSampleLines = 1024;
  if (text.size() < kExactBelow) return count_lines(text) + 1;
  const char* p = text.data();
  const char* const end = p + text.size();
  std::size_t lines = 0;
  while (lines < kSampleLines && p < end) {
    p = next_line(p, end);
    ++lines;
  }
  const double mean_length = static_cast<double>(p - text.data()) / static_cast<double>(lines);
  return static_cast<std::size_t>(1.2 * static_cast<double>(text.size()) / mean_length) + 16;
}

std::string quote(std::string_view field) {
  if (field.size() > 40) return "'" + std::string(field.substr(0, 37)) + "...'";
  return "'" + std::string(field) + "'";
}

void fail_at(const std::string& source, std::size_t line, const std::string& what) {
  throw InputError({source, line, {}}, what);
}

std::string describe(const Dialect& d) {
  std::string s = d.sep == ','    ? "comma-separated"
                  : d.sep == ';'  ? "semicolon-separated"
                  : d.sep == '\t' ? "tab-separated"
                                  : "whitespace-separated";
  if (d.decimal_comma) s += ", decimal comma";
  return s;
}

void fail_field(const std::string& source, std::size_t line, const char* row_start, const char* end, const Dialect& d,
                std::size_t field, bool not_finite) {
  // Find the text of field number `field` (1-based) for the message.
  const char* e = line_end(row_start, end);
  const char* q = row_start;
  auto skip_blanks = [&] {
    while (q < e && is_padding(*q, d)) ++q;
  };
  skip_blanks();
  for (std::size_t f = 1; f < field && q < e; ++f) {
    while (q < e && *q != d.sep && !(d.whitespace() && is_blank(*q))) ++q;
    if (!d.whitespace() && q < e) ++q;
    skip_blanks();
  }
  const char* f_end = q;
  while (f_end < e && *f_end != d.sep && !(d.whitespace() && is_blank(*f_end))) ++f_end;
  std::string_view text(q, static_cast<std::size_t>(f_end - q));
  while (!text.empty() && is_blank(text.back())) text.remove_suffix(1);
  const std::string where = "field " + std::to_string(field) + " ";
  if (not_finite)
    fail_at(source, line, where + quote(text) + " is NaN, infinite or out of range; expected a finite number");
  if (text.empty()) fail_at(source, line, where + "is empty; expected a number");
  fail_at(source, line, where + quote(text) + " is not a number (" + describe(d) + " table expected)");
}

}  // namespace kt::io::detail
