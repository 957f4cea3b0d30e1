#include "measured_child.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "bench_timer.h"

namespace overcoat::bench {

MeasuredChild runMeasuredChild(const std::vector<std::string>& argv, const std::string& stdoutPath) {
  if (argv.empty()) throw std::runtime_error("runMeasuredChild: no program");
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const double t0 = nowSeconds();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot fork for " + argv[0] + ": " + std::strerror(errno));
  if (pid == 0) {
    const int fd = open(stdoutPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || dup2(fd, STDOUT_FILENO) < 0) _exit(126);
    close(fd);
    execv(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0)
    if (errno != EINTR) throw std::runtime_error("cannot wait for " + argv[0] + ": " + std::strerror(errno));
  MeasuredChild result;
  result.seconds = nowSeconds() - t0;
  result.peakRssBytes = 1024.0 * static_cast<double>(usage.ru_maxrss);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  if (result.exitCode == 127) throw std::runtime_error("cannot run " + argv[0]);
  return result;
}

}  // namespace overcoat::bench
