#include <herdbench/sim/text/text_safety.h>

#include <cstdint>
#include <cstdio>

namespace herdbench {
namespace {

/// Length of the valid UTF-8 sequence starting at text[i], or 0.
std::size_t SequenceLength(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) {
    return static_cast<unsigned char>(text[k]);
  };
  const unsigned char lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  std::uint32_t code = 0;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
    code = lead & 0x1F;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    code = lead & 0x0F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    code = lead & 0x07;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    const unsigned char c = byte(i + k);
    if ((c & 0xC0) != 0x80) return 0;
    code = (code << 6) | (c & 0x3F);
  }
  const std::uint32_t minimum[] = {0, 0, 0x80, 0x800, 0x10000};
  if (code < minimum[length] || code > 0x10FFFF) return 0;
  if (code >= 0xD800 && code <= 0xDFFF) return 0;
  return length;
}

bool IsC1Control(std::string_view text, std::size_t i, std::size_t length) {
  // U+0080..U+009F are encoded as C2 80 .. C2 9F.
  return length == 2 && static_cast<unsigned char>(text[i]) == 0xC2 &&
         static_cast<unsigned char>(text[i + 1]) <= 0x9F;
}

bool IsAsciiControl(unsigned char c) { return c < 0x20 || c == 0x7F; }

}  // namespace

bool IsValidUtf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = SequenceLength(text, i);
    if (length == 0) return false;
    i += length;
  }
  return true;
}

bool HasUnsafeCharacters(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = SequenceLength(text, i);
    if (length == 0) return true;
    if (length == 1 && IsAsciiControl(static_cast<unsigned char>(text[i]))) return true;
    if (IsC1Control(text, i, length)) return true;
    i += length;
  }
  return false;
}

std::string Excerpt(std::string_view text, std::size_t max_bytes) {
  std::string out;
  const bool cut = text.size() > max_bytes;
  const std::size_t keep = cut ? (max_bytes > 20 ? max_bytes - 20 : max_bytes) : text.size();
  for (std::size_t i = 0; i < keep;) {
    std::size_t length = SequenceLength(text, i);
    if (length > 0 && i + length > keep) break;  // do not split a character
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (length == 1 && !IsAsciiControl(c)) {
      out += text[i];
    } else if (length > 1 && !IsC1Control(text, i, length)) {
      out.append(text.substr(i, length));
    } else {
      if (length == 0) length = 1;
      for (std::size_t k = 0; k < length; ++k) {
        const unsigned char b = static_cast<unsigned char>(text[i + k]);
        if (b == '\n') {
          out += "\\n";
        } else if (b == '\t') {
          out += "\\t";
        } else if (b == '\r') {
          out += "\\r";
        } else {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\x%02X", b);
          out += escaped;
        }
      }
    }
    i += length;
  }
  if (cut) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

}  // namespace herdbench
