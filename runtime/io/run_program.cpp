// IO - fork/exec with output capture; exec failures reported through a close-on-exec pipe.
#include "runtime/io/run_program.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace flightsim {
namespace {

// In the child: only async-signal-safe calls until exec. On failure, send errno to the parent.
[[noreturn]] void exec_child(const std::string& program, std::vector<char*>& argv, const std::string& working_dir,
                             int output_fd, int error_fd) {
  const int null_fd = ::open("/dev/null", O_RDONLY);
  if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
  ::dup2(output_fd, STDOUT_FILENO);
  ::dup2(output_fd, STDERR_FILENO);
  if (::chdir(working_dir.c_str()) == 0) ::execvp(program.c_str(), argv.data());
  const int error = errno;
  [[maybe_unused]] const auto written = ::write(error_fd, &error, sizeof error);
  ::_exit(127);
}

std::string read_all(int fd) {
  std::string text;
  char buffer[4096];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n > 0)
      text.append(buffer, static_cast<std::size_t>(n));
    else if (n == 0 || errno != EINTR)
      return text;
  }
}

}  // namespace

ProgramResult run_program(const std::string& program, const std::vector<std::string>& arguments,
                          const std::string& working_dir) {
  std::vector<std::string> args{program};
  args.insert(args.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int output_pipe[2], error_pipe[2];
  if (::pipe(output_pipe) != 0) return {false, -1, std::string("pipe: ") + std::strerror(errno)};
  if (::pipe2(error_pipe, O_CLOEXEC) != 0) {
    ::close(output_pipe[0]);
    ::close(output_pipe[1]);
    return {false, -1, std::string("pipe: ") + std::strerror(errno)};
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(output_pipe[0]);
    ::close(error_pipe[0]);
    exec_child(program, argv, working_dir, output_pipe[1], error_pipe[1]);
  }
  ::close(output_pipe[1]);
  ::close(error_pipe[1]);
  ProgramResult result;
  if (pid < 0) {
    result.output = std::string("fork: ") + std::strerror(errno);
  } else {
    result.output = read_all(output_pipe[0]);
    int exec_error = 0;
    const bool exec_failed = ::read(error_pipe[0], &exec_error, sizeof exec_error) == sizeof exec_error;
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (exec_failed) {
      result.output = "cannot run '" + program + "': " + std::strerror(exec_error);
    } else {
      result.started = true;
      result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
  }
  ::close(output_pipe[0]);
  ::close(error_pipe[0]);
  return result;
}

}  // namespace flightsim
