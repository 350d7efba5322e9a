#pragma once
// UTF-8 validity of text read from model files: names label CSV columns and
// messages, and TinyXML reads past a truncated sequence.

#include <cstddef>
#include <string_view>

namespace hamilton {

/// The byte offset of the first byte that does not start or continue a
/// whole UTF-8 sequence (a stray continuation byte, a lead byte whose
/// sequence is cut short); std::string_view::npos when all of it is valid.
std::size_t invalid_utf8_offset(std::string_view text);

}  // namespace hamilton
