#pragma once
// A piece of an input file quoted in a one-line message: at most max_chars characters,
// control bytes and bytes outside printable ASCII shown as \xNN, "..." when cut. A
// binary file's "header" or a 10 MB number would otherwise be printed whole, newlines
// and terminal escapes included.
#include <cstdio>
#include <string>

namespace inlane::sim {

inline std::string text_excerpt(const std::string& text, std::size_t max_chars = 60) {
  std::string out;
  for (const char c : text) {
    if (out.size() >= max_chars) return out + "...";
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      out += c;
    } else {
      char escaped[5];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", byte);
      out += escaped;
    }
  }
  return out;
}

}  // namespace inlane::sim
