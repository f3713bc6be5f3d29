#include "app/video/ffmpeg_encoder.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

extern char** environ;

namespace app {
namespace {

// The last non-empty line of ffmpeg's log, which names what went wrong.
std::string lastLogLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last;
}

}  // namespace

std::string findFfmpeg() {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (const char* env = std::getenv("SUTURESIM_FFMPEG"); env && *env)
    return fs::is_regular_file(env, ec) && access(env, X_OK) == 0 ? std::string(env) : std::string();
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / "ffmpeg";
    if (fs::is_regular_file(candidate, ec) && access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return {};
}

FfmpegEncoder::~FfmpegEncoder() {
  if (isOpen()) finish();
}

std::string FfmpegEncoder::open(const std::string& path, int width, int height, double fps) {
  namespace fs = std::filesystem;
  if (isOpen()) return "the encoder is already open";
  const std::string ffmpeg = findFfmpeg();
  if (ffmpeg.empty()) return "cannot find the ffmpeg program (install the Debian package ffmpeg)";
  if (width <= 0 || height <= 0 || width % 2 || height % 2)
    return "video size " + std::to_string(width) + "x" + std::to_string(height) + " must be even and positive";
  std::error_code ec;
  if (fs::is_directory(path, ec)) return "--video '" + path + "' is a directory";
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec)) return "--video '" + path + "': directory '" + dir.string() + "' does not exist";
  if (access(dir.c_str(), W_OK) != 0) return "--video '" + path + "': directory '" + dir.string() + "' is not writable";

  // A stray SIGPIPE from a dying ffmpeg must not kill the trainer: writes then fail with EPIPE.
  signal(SIGPIPE, SIG_IGN);
  int fds[2];
  if (pipe(fds) != 0) return std::string("cannot create a pipe to ffmpeg: ") + std::strerror(errno);
  logPath_ = (fs::temp_directory_path(ec) / ("suturesim-ffmpeg-" + std::to_string(getpid()) + "-" +
                                             std::to_string(reinterpret_cast<std::uintptr_t>(this)) + ".log"))
                 .string();
  char sizeArg[32], fpsArg[32];
  std::snprintf(sizeArg, sizeof sizeArg, "%dx%d", width, height);
  std::snprintf(fpsArg, sizeof fpsArg, "%.6g", fps);
  std::vector<std::string> args = {ffmpeg, "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
                                   "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", sizeArg, "-r", fpsArg,
                                   "-i", "-", "-c:v", "libx264", "-preset", "veryfast", "-crf", "20",
                                   "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", path};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, logPath_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  if (rc != 0) {
    close(fds[1]);
    return "cannot start " + ffmpeg + ": " + std::strerror(rc);
  }
  fcntl(fds[1], F_SETFD, FD_CLOEXEC);
  pid_ = pid;
  pipe_ = fds[1];
  width_ = width;
  height_ = height;
  frames_ = 0;
  path_ = path;
  return {};
}

std::string FfmpegEncoder::writeFrame(const std::vector<std::uint8_t>& rgb) {
  if (!isOpen()) return "the encoder is not open";
  const std::size_t bytes = 3 * static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  if (rgb.size() != bytes) return "frame of " + std::to_string(rgb.size()) + " bytes, expected " + std::to_string(bytes);
  std::size_t done = 0;
  while (done < bytes) {
    const ssize_t n = write(pipe_, rgb.data() + done, bytes - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string reason = finish();
      return "ffmpeg stopped reading frames" + (reason.empty() ? std::string() : ": " + reason);
    }
    done += static_cast<std::size_t>(n);
  }
  ++frames_;
  return {};
}

std::string FfmpegEncoder::finish() {
  if (!isOpen()) return {};
  close(pipe_);
  pipe_ = -1;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  std::string result;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string line = lastLogLine(logPath_);
    result = "ffmpeg failed writing '" + path_ + "'" +
             (WIFEXITED(status) ? " (exit status " + std::to_string(WEXITSTATUS(status)) + ")" : std::string(" (killed)")) +
             (line.empty() ? std::string() : ": " + line);
  }
  std::remove(logPath_.c_str());
  return result;
}

}  // namespace app
