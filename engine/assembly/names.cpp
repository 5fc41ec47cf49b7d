// Names as UTF-8 (names.hpp).
#include "blockplan/names.hpp"

namespace blockplan {

bool valid_utf8(const std::string& bytes) {
  const auto* s = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t n = bytes.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    int more;
    unsigned code;
    if (c >= 0xC2 && c <= 0xDF) more = 1, code = c & 0x1F;
    else if (c >= 0xE0 && c <= 0xEF) more = 2, code = c & 0x0F;
    else if (c >= 0xF0 && c <= 0xF4) more = 3, code = c & 0x07;
    else return false;
    if (i + static_cast<std::size_t>(more) >= n) return false;  // cut short
    for (int k = 1; k <= more; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) return false;
      code = (code << 6) | (s[i + k] & 0x3F);
    }
    if ((more == 2 && (code < 0x800 || (code >= 0xD800 && code <= 0xDFFF))) ||
        (more == 3 && (code < 0x10000 || code > 0x10FFFF)))
      return false;
    i += static_cast<std::size_t>(more) + 1;
  }
  return true;
}

std::string utf8_name(const std::string& bytes) {
  if (valid_utf8(bytes)) return bytes;
  std::string out;
  out.reserve(bytes.size() * 2);
  for (const char ch : bytes) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x80) {
      out += ch;
    } else {
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
    }
  }
  return out;
}

}  // namespace blockplan
