#include "measured_child.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "bench_timer.h"

namespace overcoat::bench {
namespace {

int exitStatusOf(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }

}  // namespace

MeasuredChild runMeasuredChild(const std::vector<std::string>& argv, const std::string& stdoutPath) {
  if (argv.empty()) throw std::runtime_error("runMeasuredChild: no program");
  const std::string resultPath = stdoutPath + ".rusage";
  std::remove(resultPath.c_str());
  std::vector<std::string> launcher = {"/proc/self/exe", kMeasuredLauncherFlag, resultPath};
  launcher.insert(launcher.end(), argv.begin(), argv.end());
  std::vector<char*> args;
  for (const std::string& a : launcher) args.push_back(const_cast<char*>(a.c_str()));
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
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("cannot wait for " + argv[0] + ": " + std::strerror(errno));
  MeasuredChild result;
  result.seconds = nowSeconds() - t0;
  result.exitCode = exitStatusOf(status);
  if (result.exitCode == 127) throw std::runtime_error("cannot run " + argv[0]);
  long peakKb = -1;
  int programStatus = -1;
  std::ifstream in(resultPath);
  if (!(in >> peakKb >> programStatus) || peakKb < 0)
    throw std::runtime_error("the launcher of " + argv[0] + " left no measurement in " + resultPath);
  std::remove(resultPath.c_str());
  result.peakRssBytes = 1024.0 * static_cast<double>(peakKb);
  return result;
}

int runAsMeasuredLauncher(int argc, char** argv) {
  if (argc < 4) return 126;
  const char* resultPath = argv[2];
  const pid_t pid = fork();
  if (pid < 0) return 126;
  if (pid == 0) {
    execv(argv[3], argv + 3);
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0)
    if (errno != EINTR) return 126;
  const int exitStatus = exitStatusOf(status);
  if (FILE* f = std::fopen(resultPath, "w")) {
    std::fprintf(f, "%ld %d\n", static_cast<long>(usage.ru_maxrss), exitStatus);
    std::fclose(f);
  }
  return exitStatus;
}

MeasuredChild runMeasuredCli(const std::vector<std::string>& args, const std::string& stdoutPath, const std::string& what) {
  std::vector<std::string> argv = {OVERCOAT_CLI};
  argv.insert(argv.end(), args.begin(), args.end());
  const MeasuredChild child = runMeasuredChild(argv, stdoutPath);
  if (child.exitCode != 0)
    throw std::runtime_error(what + " exited " + std::to_string(child.exitCode) + " (" + readTextFile(stdoutPath) + ")");
  return child;
}

std::string readTextFile(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace overcoat::bench
