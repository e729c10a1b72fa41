#pragma once

// Checks and cuts for text that came from the user (scenario files, --set,
// results files) before it reaches an output, a file name or a message.

#include <cstddef>
#include <string>
#include <string_view>

namespace herdbench {

/// True when `text` is well-formed UTF-8 (no overlong forms, no surrogates,
/// nothing above U+10FFFF).
bool IsValidUtf8(std::string_view text);

/// True when `text` holds an ASCII control character (U+0000..U+001F or
/// U+007F), a C1 control (U+0080..U+009F) or is not valid UTF-8: text that
/// must not reach a terminal or a Markdown table as it is.
bool HasUnsafeCharacters(std::string_view text);

/// `text` made safe to print: control characters and bytes that are not
/// valid UTF-8 become \xNN (\n, \t, \r as such), and text longer than
/// `max_bytes` is cut to its start followed by "... (N bytes)".
std::string Excerpt(std::string_view text, std::size_t max_bytes = 60);

}  // namespace herdbench
