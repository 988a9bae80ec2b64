// Child processes for tests that run the programs (jointsim, jointd, jointctl): a long-running
// child with its stderr on a pipe (wait for a line, wait for exit, killed on destruction), and a
// one-shot run that captures stdout, stderr and the exit status.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cstdint>
#include <string>
#include <vector>

#include "tests/support/cycle_clock.hpp"

extern char** environ;

namespace jointd::test {

// A child process with its stderr on a pipe.
struct Child {
  pid_t pid = -1;
  int err_fd = -1;
  std::string err;
  bool start(const std::vector<std::string>& args) {
    int p[2];
    if (pipe(p) != 0) return false;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, p[1], 2);
    posix_spawn_file_actions_addclose(&fa, p[0]);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int rc = posix_spawn(&pid, args[0].c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    close(p[1]);
    err_fd = p[0];
    fcntl(err_fd, F_SETFL, O_NONBLOCK);
    return rc == 0;
  }
  void read_err() {
    char buf[4096];
    ssize_t n;
    while ((n = read(err_fd, buf, sizeof buf)) > 0) err.append(buf, static_cast<std::size_t>(n));
  }
  bool wait_for(const std::string& text, double seconds) {
    const std::int64_t end = mono_ns() + static_cast<std::int64_t>(seconds * 1e9);
    while (mono_ns() < end) {
      read_err();
      if (err.find(text) != std::string::npos) return true;
      pollfd pf{err_fd, POLLIN, 0};
      poll(&pf, 1, 20);
    }
    return false;
  }
  // Like wait_for, for text that appears at or after offset `from` of err.
  bool wait_for_after(const std::string& text, std::size_t from, double seconds) {
    const std::int64_t end = mono_ns() + static_cast<std::int64_t>(seconds * 1e9);
    while (mono_ns() < end) {
      read_err();
      if (err.find(text, from) != std::string::npos) return true;
      pollfd pf{err_fd, POLLIN, 0};
      poll(&pf, 1, 20);
    }
    return false;
  }
  // Waits for exit (kills after `seconds`); returns the exit status or -1.
  int wait_exit(double seconds) {
    const std::int64_t end = mono_ns() + static_cast<std::int64_t>(seconds * 1e9);
    int status = 0;
    while (mono_ns() < end) {
      const pid_t r = waitpid(pid, &status, WNOHANG);
      read_err();
      if (r == pid) {
        pid = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      usleep(5000);
    }
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    pid = -1;
    return -1;
  }
  ~Child() {
    if (pid > 0) {
      kill(pid, SIGKILL);
      int s;
      waitpid(pid, &s, 0);
    }
    if (err_fd >= 0) close(err_fd);
  }
};

struct RunResult {
  int exit_status = -1;  // -1: killed (timeout) or not started
  std::string out, err;
};

// Runs a program to completion (killed after `seconds`), feeding `input` on stdin.
inline RunResult run_program(const std::vector<std::string>& args, double seconds = 30,
                             const std::string& input = "") {
  RunResult r;
  int in[2], out[2], err[2];
  if (pipe(in) != 0 || pipe(out) != 0 || pipe(err) != 0) return r;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, in[0], 0);
  posix_spawn_file_actions_adddup2(&fa, out[1], 1);
  posix_spawn_file_actions_adddup2(&fa, err[1], 2);
  for (int fd : {in[1], out[0], err[0]}) posix_spawn_file_actions_addclose(&fa, fd);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0].c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(in[0]);
  close(out[1]);
  close(err[1]);
  if (rc != 0) {
    close(in[1]);
    close(out[0]);
    close(err[0]);
    return r;
  }
  if (!input.empty()) (void)!write(in[1], input.data(), input.size());
  close(in[1]);
  const std::int64_t end = mono_ns() + static_cast<std::int64_t>(seconds * 1e9);
  bool open_out = true, open_err = true;
  while ((open_out || open_err) && mono_ns() < end) {
    pollfd fds[2] = {{out[0], POLLIN, 0}, {err[0], POLLIN, 0}};
    poll(fds, 2, 20);
    char buf[4096];
    for (int k = 0; k < 2; ++k) {
      if (!(fds[k].revents & (POLLIN | POLLHUP))) continue;
      const ssize_t n = read(fds[k].fd, buf, sizeof buf);
      if (n > 0)
        (k == 0 ? r.out : r.err).append(buf, static_cast<std::size_t>(n));
      else
        (k == 0 ? open_out : open_err) = false;
    }
  }
  int status = 0;
  if (open_out || open_err) kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  close(out[0]);
  close(err[0]);
  if (!open_out && !open_err && WIFEXITED(status)) r.exit_status = WEXITSTATUS(status);
  return r;
}

}  // namespace jointd::test
