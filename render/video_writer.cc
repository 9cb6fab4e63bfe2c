#include "render/video_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace switchopt::render {
namespace {

bool IsExecutable(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(path.c_str(), X_OK) == 0;
}

// The last non-empty line of ffmpeg's log, for the error message.
std::string LastLogLine(const std::string& log_path) {
  std::ifstream in(log_path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last.empty() ? "" : ": " + last;
}

// A write to a pipe whose reader died raises SIGPIPE, which would kill the whole process; the failed write
// (EPIPE) is reported instead.
void IgnoreSigpipe() {
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ignore, nullptr);
}

}  // namespace

std::string FfmpegProgram() {
  const char* env = std::getenv("SWITCHOPT_FFMPEG");
  const std::string program = env && *env ? env : "ffmpeg";
  const std::string hint = " (install Debian's ffmpeg: apt-get install ffmpeg, or point SWITCHOPT_FFMPEG at an ffmpeg)";
  if (program.find('/') != std::string::npos) {
    if (IsExecutable(program)) return program;
    throw std::runtime_error("ffmpeg not found: '" + program + "' (SWITCHOPT_FFMPEG) is not an executable file" + hint);
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && IsExecutable(dir + "/" + program)) return dir + "/" + program;
  throw std::runtime_error("ffmpeg not found: no '" + program + "' on PATH" + hint);
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
  if (width < 16 || height < 16 || width % 2 || height % 2)
    throw std::invalid_argument("video width and height must be even and >= 16 pixels");
  if (!(fps > 0 && fps <= 240)) throw std::invalid_argument("video fps must be in (0, 240]");
  const std::string program = FfmpegProgram();
  IgnoreSigpipe();
  char log_template[] = "/tmp/switchopt_ffmpeg_XXXXXX";
  const int log_fd = mkstemp(log_template);
  if (log_fd < 0) throw std::runtime_error(std::string("cannot create ffmpeg's log file: ") + std::strerror(errno));
  log_path_ = log_template;
  int fds[2];
  if (pipe(fds) != 0) {
    close(log_fd);
    throw std::runtime_error(std::string("cannot create a pipe to ffmpeg: ") + std::strerror(errno));
  }
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = std::to_string(fps);
  std::vector<std::string> args = {program, "-hide_banner", "-loglevel", "error", "-nostdin", "-y", "-f", "rawvideo",
                                   "-pix_fmt", "rgb24", "-s", size, "-r", rate, "-i", "pipe:0", "-c:v", "libx264",
                                   "-pix_fmt", "yuv420p", "-movflags", "+faststart", path};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  const int rc = posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  close(log_fd);
  if (rc != 0) {
    close(fds[1]);
    unlink(log_path_.c_str());
    pid_ = -1;
    throw std::runtime_error("cannot start '" + program + "': " + std::strerror(rc));
  }
  pipe_ = fdopen(fds[1], "wb");
}

VideoWriter::~VideoWriter() {
  if (pipe_) std::fclose(pipe_);
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
  }
  if (!log_path_.empty()) unlink(log_path_.c_str());
}

void VideoWriter::Write(const Image& frame) {
  if (frame.width != width_ || frame.height != height_)
    throw std::invalid_argument("VideoWriter: frame size differs from the video's");
  if (!pipe_) throw std::runtime_error("VideoWriter: already finished");
  if (std::fwrite(frame.rgb.data(), 1, frame.rgb.size(), pipe_) != frame.rgb.size())
    throw std::runtime_error("ffmpeg stopped reading frames for '" + path_ + "'" + LastLogLine(log_path_));
}

void VideoWriter::Finish() {
  if (!pipe_) throw std::runtime_error("VideoWriter: already finished");
  const bool flushed = std::fclose(pipe_) == 0;
  pipe_ = nullptr;
  int status = 0;
  const pid_t pid = pid_;
  pid_ = -1;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || !flushed)
    throw std::runtime_error("ffmpeg could not write '" + path_ + "'" + LastLogLine(log_path_));
}

}  // namespace switchopt::render
