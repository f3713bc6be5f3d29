#pragma once
// Runs a shell command for the app tests, capturing stdout and stderr.

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace app::testing_process {

struct Result {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `command` is a shell command line; stderr goes through a file in `dir`.
inline Result run(const std::string& command, const std::filesystem::path& dir) {
  const std::filesystem::path errFile = dir / "stderr.txt";
  Result r;
  FILE* pipe = ::popen((command + " 2>'" + errFile.string() + "'").c_str(), "r");
  if (pipe == nullptr) return r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  const int status = ::pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = readFile(errFile);
  return r;
}

}  // namespace app::testing_process
