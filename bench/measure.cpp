// Runs a command RUNS times and prints the median and minimum wall time, the median CPU time
// (user + system, which a loaded machine disturbs less than wall time) and the peak resident
// memory, all from wait4's rusage, so that whole-process figures need no GNU time or hyperfine.
// Usage: measure RUNS [--stdin FILE] -- COMMAND [ARGS...]
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: measure RUNS [--stdin FILE] -- COMMAND [ARGS...]\n");
    return 2;
  }
  int runs = std::atoi(argv[1]);
  const char* input = nullptr;
  int i = 2;
  if (std::strcmp(argv[i], "--stdin") == 0) {
    input = argv[i + 1];
    i += 2;
  }
  if (std::strcmp(argv[i], "--") != 0) return 2;
  char** command = argv + i + 1;
  std::vector<double> ms, cpu;
  long peak_kib = 0;
  for (int r = 0; r < runs; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    pid_t pid = fork();
    if (pid == 0) {
      int null = open("/dev/null", O_WRONLY);
      dup2(null, 1);
      if (input != nullptr) {
        int in = open(input, O_RDONLY);
        dup2(in, 0);
      }
      execvp(command[0], command);
      _exit(127);
    }
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    auto t1 = std::chrono::steady_clock::now();
    if (!WIFEXITED(status) || (WEXITSTATUS(status) != 0 && WEXITSTATUS(status) != 1)) {
      std::fprintf(stderr, "measure: %s failed (status %d)\n", command[0], status);
      return 1;
    }
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    auto to_ms = [](const timeval& t) {
      return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_usec) / 1e3;
    };
    cpu.push_back(to_ms(usage.ru_utime) + to_ms(usage.ru_stime));
    peak_kib = std::max(peak_kib, usage.ru_maxrss);
  }
  std::sort(ms.begin(), ms.end());
  std::sort(cpu.begin(), cpu.end());
  std::printf("wall median %8.2f ms  min %8.2f ms   cpu median %8.2f ms   peak RSS %6.1f MiB   (%d runs)\n",
              ms[ms.size() / 2], ms[0], cpu[cpu.size() / 2], static_cast<double>(peak_kib) / 1024.0, runs);
  return 0;
}
