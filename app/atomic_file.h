#pragma once
// Writing a file so that a crash never leaves half of it.

#include <string>

namespace app {

// Writes text to a temporary file next to path, then renames it over path: path holds either
// its old content or all of text. Returns an empty string, or what went wrong.
std::string writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace app
