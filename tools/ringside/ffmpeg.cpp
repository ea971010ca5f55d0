#include "ffmpeg.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

extern char** environ;

namespace ringside::cli {

std::optional<std::string> find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  const std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  for (size_t from = 0;;) {
    const size_t colon = dirs.find(':', from);
    const std::string dir = dirs.substr(from, colon == std::string::npos ? std::string::npos : colon - from);
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + program;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0) {
      // Absolute: ffmpeg is started in the frames' folder, where a relative name would mean another file.
      std::error_code ec;
      const auto absolute = std::filesystem::absolute(candidate, ec);
      return ec ? candidate : absolute.string();
    }
    if (colon == std::string::npos) return std::nullopt;
    from = colon + 1;
  }
}

Status encode_mp4(const std::string& ffmpeg, const std::string& frames_dir, const std::string& mp4, const std::string& target) {
  std::error_code ec;
  const std::string out = "file:" + std::filesystem::absolute(mp4, ec).string();
  if (ec) return Error::io(target, "cannot write: " + ec.message());
  std::vector<std::string> args = {ffmpeg, "-nostdin", "-hide_banner", "-loglevel", "error", "-y", "-f", "image2", "-framerate", "30",
                                   "-start_number", "0", "-i", "frame_%05d.png", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                                   "-f", "mp4", out};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int err_pipe[2];
  if (::pipe2(err_pipe, O_CLOEXEC) != 0) return Error::io(target, std::string("cannot run ffmpeg: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  posix_spawn_file_actions_addchdir_np(&actions, frames_dir.c_str());
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(err_pipe[1]);
  if (spawned != 0) {
    ::close(err_pipe[0]);
    return Error::io(target, "cannot run " + ffmpeg + ": " + std::strerror(spawned));
  }
  std::string said;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(err_pipe[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    if (said.size() < 64 * 1024) said.append(buf, static_cast<size_t>(n));  // keep reading: ffmpeg must not block on a full pipe
  }
  ::close(err_pipe[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
  while (!said.empty() && (said.back() == '\n' || said.back() == '\r')) said.pop_back();
  const size_t last = said.rfind('\n');
  const std::string line = last == std::string::npos ? said : said.substr(last + 1);
  std::string why = WIFEXITED(status) ? "ffmpeg exited with " + std::to_string(WEXITSTATUS(status))
                                      : "ffmpeg was killed by signal " + std::to_string(WTERMSIG(status));
  return Error::io(target, "cannot encode the video: " + why + (line.empty() ? "" : " (" + printable(line) + ")"));
}

}  // namespace ringside::cli
