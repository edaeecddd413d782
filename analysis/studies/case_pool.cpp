#include "case_pool.hpp"

#include <fcntl.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string_view>
#include <thread>

#include "io/csv_field.hpp"
#include "run/interrupt.hpp"
#include "io/run_file_reader.hpp"
#include "io/scene_reader.hpp"
#include "run/checkpoint.hpp"

namespace kolsky {

namespace {

namespace fs = std::filesystem;

std::string self_path() {
  std::error_code ec;
  const auto p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the kolsky program (/proc/self/exe)");
  return p.string();
}

// Starts `kolsky run` for a case with its output and log in `dir`; returns the child's pid. A case
// with a checkpoint of this build, scene and overrides goes on from it (--resume). The child is
// sent SIGTERM when this process ends, however it ends: it then writes a checkpoint and stops, and
// no orphan goes on writing into a directory that the next sweep will use.
pid_t spawn_case(const std::string& self, const SweepCase& c, const std::string& dir, int threads) {
  fs::create_directories(dir);
  std::vector<std::string> args = {self, "run", c.scene, "-o", dir, "-q", "--threads", std::to_string(threads)};
  for (const auto& o : c.overrides) {
    args.push_back("--set");
    args.push_back(o);
  }
  if (checkpoint_resumable(dir, c.scene, c.overrides)) args.push_back("--resume");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // A case is a run of its own, not a part of this rank's MPI launch: without the launcher's
  // variables it does not take itself for one rank of a run split over the sweep's ranks.
  std::vector<char*> envp;
  for (char** v = environ; *v; ++v) {
    const std::string_view name(*v);
    if (name.starts_with("OMPI_") || name.starts_with("PMIX_") || name.starts_with("PMI_")) continue;
    envp.push_back(*v);
  }
  envp.push_back(nullptr);
  const std::string log = dir + "/log.txt";
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start " + self + " for case " + c.name + ": " + std::strerror(errno));
  if (pid == 0) {
    // Between fork and exec only async-signal-safe calls.
    if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0 || getppid() != parent) _exit(127);  // the parent is gone already
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0 || dup2(fd, STDOUT_FILENO) < 0 || dup2(fd, STDERR_FILENO) < 0) _exit(127);
    execve(self.c_str(), argv.data(), envp.data());
    _exit(127);
  }
  return pid;
}

// Cores this process may run on (its affinity mask, which batch systems set), at least 1.
int usable_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, CPU_COUNT(&set));
}

}  // namespace

std::string case_dir(const std::string& cases_dir, const SweepCase& c) { return cases_dir + "/" + c.name; }

bool run_completed(const std::string& dir, const SweepCase& c) {
  const std::string h5 = dir + "/run.h5";
  if (!fs::exists(h5)) return false;
  try {
    const RunFileReader f(h5);
    // A run with a loading is done when its account of what it measured (/summary) is there too.
    const bool measured = f.text_or("/meta", "loading", "none") == "none" || f.has_attribute("/summary", "test");
    return f.text_or("/meta", "status", "") == "completed" && f.text_or("/meta", "scene_path", "") == c.scene &&
           f.text_or("/meta", "overrides", "") == join_overrides(c.overrides) && measured;
  } catch (const InputError&) {
    return false;  // unreadable: run it again
  }
}

void run_case_pool(const std::vector<const SweepCase*>& cases, const PoolOptions& options) {
  PoolOptions o = options;
  const int cores = usable_cores();
  if (o.parallel * o.threads_per_run > cores) {
    // More threads than cores: every barrier of every step waits for a thread that is not running.
    const int threads = std::min(o.threads_per_run, cores), parallel = std::max(1, cores / threads);
    std::cout << o.tag << o.parallel << " run(s) at once x " << o.threads_per_run << " thread(s) is more than the " << cores
              << " core(s) this process may use: " << parallel << " x " << threads << " instead (results do not depend on it)\n";
    o.parallel = parallel;
    o.threads_per_run = threads;
  }
  const std::string self = o.program.empty() ? self_path() : o.program;
  std::map<pid_t, const SweepCase*> running;
  std::size_t next = 0;
  auto reap = [&](bool block) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, block ? 0 : WNOHANG);
    if (pid <= 0) return false;
    const auto it = running.find(pid);
    if (it == running.end()) return true;
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::cout << o.tag << it->second->name << ": "
              << (code == 0 ? "completed" : code == 3 ? "stopped (see its log.txt)" : "failed, exit " + std::to_string(code))
              << "\n"
              << std::flush;
    running.erase(it);
    return true;
  };
  while (next < cases.size() || !running.empty()) {
    if (interrupt_signal().load()) {
      for (const auto& [pid, c] : running) kill(pid, SIGTERM);  // each run writes what it has
      while (!running.empty()) reap(true);
      break;
    }
    if (next < cases.size() && static_cast<int>(running.size()) < o.parallel) {
      const SweepCase* c = cases[next++];
      const std::string dir = case_dir(o.cases_dir, *c);
      if (run_completed(dir, *c)) {
        std::cout << o.tag << c->name << ": done already\n";
        continue;
      }
      std::cout << o.tag << c->name << ": running\n" << std::flush;
      running[spawn_case(self, *c, dir, o.threads_per_run)] = c;
      continue;
    }
    if (!reap(false)) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace kolsky
