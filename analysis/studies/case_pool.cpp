#include "case_pool.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <stdexcept>
#include <thread>

#include "io/csv_field.hpp"
#include "run/interrupt.hpp"
#include "io/run_file_reader.hpp"
#include "io/scene_reader.hpp"

extern char** environ;

namespace kolsky {

namespace {

namespace fs = std::filesystem;

std::string self_path() {
  std::error_code ec;
  const auto p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the kolsky program (/proc/self/exe)");
  return p.string();
}

// Starts `kolsky run` for a case with its output and log in `dir`; returns the child's pid.
pid_t spawn_case(const std::string& self, const SweepCase& c, const std::string& dir, int threads) {
  fs::create_directories(dir);
  std::vector<std::string> args = {self, "run", c.scene, "-o", dir, "-q", "--threads", std::to_string(threads)};
  for (const auto& o : c.overrides) {
    args.push_back("--set");
    args.push_back(o);
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string log = dir + "/log.txt";
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, self.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (err != 0) throw std::runtime_error("cannot start " + self + " for case " + c.name);
  return pid;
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

void run_case_pool(const std::vector<const SweepCase*>& cases, const PoolOptions& o) {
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
