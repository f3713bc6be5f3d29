#pragma once
// Writing a file so that a crash never leaves half of it.

#include <string>

namespace app {

// Writes text to a temporary file next to path, then renames it over path: path holds either
// its old content or all of text. Returns an empty string, or what went wrong.
std::string writeFileAtomically(const std::string& path, const std::string& text);

// Empty when a file can be written at `path`, else why not (for --report, --video, ...).
std::string checkOutputPath(const std::string& option, const std::string& path);

}  // namespace app
