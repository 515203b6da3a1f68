// The generated blocks of the docs (the key table in doc/manifest.md, the physics guard's
// table in doc/tests.md): the text between "<!-- NAME:begin -->\n" and "<!-- NAME:end -->"
// is rewritten, the rest kept byte for byte.
#pragma once

#include <string>

namespace bedload {

// Puts `content` between the block's two marks in `text`; false (text untouched) when the
// block is missing.
inline bool splice_marked_block(std::string& text, const std::string& name,
                                const std::string& content) {
  const std::string begin = "<!-- " + name + ":begin -->\n", end = "<!-- " + name + ":end -->";
  const auto a = text.find(begin);
  const auto b = a == std::string::npos ? a : text.find(end, a);
  if (b == std::string::npos) return false;
  text = text.substr(0, a + begin.size()) + content + text.substr(b);
  return true;
}

}  // namespace bedload
