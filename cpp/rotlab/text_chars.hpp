// The characters of text a person types, as both text readers see them
// (parse.cpp, rotation_text.cpp), so that their columns agree: UTF-8 code
// points, the white space they skip, line breaks.
#pragma once

#include <cstddef>
#include <string_view>

namespace rotlab::text {

constexpr char32_t kNotUtf8 = 0xFFFFFFFF;

// The code point at s[i] and its length in bytes. A byte that does not start a
// valid shortest-form sequence is one character of its own (kNotUtf8), so any
// byte string can be walked and every byte has a column.
inline std::size_t decodeUtf8(std::string_view s, std::size_t i, char32_t& cp) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte(i);
  cp = kNotUtf8;
  if (b0 < 0x80) {
    cp = b0;
    return 1;
  }
  std::size_t length = 0;
  char32_t value = 0;
  unsigned char low = 0x80, high = 0xBF;  // range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    length = 2;
    value = b0 & 0x1F;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    length = 3;
    value = b0 & 0x0F;
    if (b0 == 0xE0) low = 0xA0;   // overlong
    if (b0 == 0xED) high = 0x9F;  // surrogates
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    length = 4;
    value = b0 & 0x07;
    if (b0 == 0xF0) low = 0x90;   // overlong
    if (b0 == 0xF4) high = 0x8F;  // above U+10FFFF
  } else {
    return 1;
  }
  if (i + length > s.size()) return 1;
  for (std::size_t k = 1; k < length; ++k) {
    const unsigned char b = byte(i + k);
    if (b < (k == 1 ? low : 0x80) || b > (k == 1 ? high : 0xBF)) return 1;
    value = (value << 6) | (b & 0x3F);
  }
  cp = value;
  return length;
}

// Pasted text brings no-break and thin spaces and a byte order mark.
inline bool isSpace(char32_t c) {
  return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == 0xA0 || (c >= 0x2000 && c <= 0x200B) || c == 0x202F ||
         c == 0x205F || c == 0x3000 || c == 0xFEFF;
}

// CRLF, LF or a lone CR: the length of the line break at s[i], or 0.
inline std::size_t lineBreakAt(std::string_view s, std::size_t i) {
  if (i >= s.size()) return 0;
  if (s[i] == '\r') return i + 1 < s.size() && s[i + 1] == '\n' ? 2 : 1;
  return s[i] == '\n' ? 1 : 0;
}

}  // namespace rotlab::text
