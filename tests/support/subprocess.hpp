// The tests' one child-process helper, for tests that run the programs (jointd, jointsim,
// jointctl, helpers): a child on pipes — stdin, stderr, and stdout unless it goes to the test's
// own (a daemon whose output is only read in the test log) — with waits for a line, for text on
// stderr and for the exit, each with a deadline so a hung child fails the test instead of
// stalling it; killed on destruction. run_program runs one to completion. Started by
// posix_spawn (not fork: the tests' processes have DDS threads).
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "drivers/util/clock.hpp"

extern char** environ;

namespace jointd::test {

// A deadline's length: seconds, or any std::chrono duration.
struct Timeout {
  double seconds;
  Timeout(double s) : seconds(s) {}  // NOLINT: implicit, as the waits are written
  template <class Rep, class Period>
  Timeout(std::chrono::duration<Rep, Period> d)  // NOLINT
      : seconds(std::chrono::duration<double>(d).count()) {}
  std::int64_t deadline_ns() const {
    return util::monotonic_now_ns() + static_cast<std::int64_t>(seconds * 1e9);
  }
};

enum class Stdout { kPipe, kInherit };

class Subprocess {
 public:
  struct Result {
    int exit_code = -1;  // -1: killed after the deadline, by a signal, or not started
    std::string out, err;
  };

  Subprocess() = default;
  // Starts `path` with `args` (argv[0] is path); throws if it cannot.
  Subprocess(const std::string& path, const std::vector<std::string>& args,
             Stdout out = Stdout::kPipe) {
    std::vector<std::string> argv = {path};
    argv.insert(argv.end(), args.begin(), args.end());
    if (!start(argv, out)) throw std::runtime_error("cannot start " + path);
  }
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;
  ~Subprocess() {
    close_stdin();
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    for (int fd : {out_, err_})
      if (fd >= 0) close(fd);
  }

  // Starts argv[0] with argv; false if it cannot (no pipes, no such program).
  bool start(const std::vector<std::string>& argv, Stdout out = Stdout::kPipe) {
    int in[2], o[2] = {-1, -1}, e[2];
    if (pipe2(in, O_CLOEXEC) != 0 || pipe2(e, O_CLOEXEC) != 0) return false;
    if (out == Stdout::kPipe && pipe2(o, O_CLOEXEC) != 0) return false;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, in[0], 0);
    if (out == Stdout::kPipe) posix_spawn_file_actions_adddup2(&fa, o[1], 1);
    posix_spawn_file_actions_adddup2(&fa, e[1], 2);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const int rc = posix_spawn(&pid_, argv[0].c_str(), &fa, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    for (int fd : {in[0], o[1], e[1]})
      if (fd >= 0) close(fd);
    in_ = in[1];
    out_ = o[0];
    err_ = e[0];
    for (int fd : {out_, err_})
      if (fd >= 0) fcntl(fd, F_SETFL, O_NONBLOCK);
    signal(SIGPIPE, SIG_IGN);  // a child that exits early must not kill the test
    if (rc != 0) pid_ = -1;
    return rc == 0;
  }

  pid_t pid() const { return pid_; }

  bool write_stdin(const std::string& text) {
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t n = write(in_, text.data() + done, text.size() - done);
      if (n <= 0) return false;
      done += static_cast<std::size_t>(n);
    }
    return true;
  }
  void close_stdin() {
    if (in_ >= 0) close(in_);
    in_ = -1;
  }
  // SIGINT as Ctrl-C would send it, SIGTERM as systemd would.
  void send_signal(int sig) {
    if (pid_ > 0) kill(pid_, sig);
  }

  // One line from the child's stdout (without '\n'), or nullopt on EOF or after the deadline.
  std::optional<std::string> read_line(Timeout timeout) {
    const std::int64_t end = timeout.deadline_ns();
    for (bool open = out_ >= 0;;) {
      const std::size_t nl = out_buf_.find('\n');
      if (nl != std::string::npos) {
        std::string line = out_buf_.substr(0, nl);
        out_buf_.erase(0, nl + 1);
        return line;
      }
      if (!open || !wait_readable(out_, end)) return std::nullopt;
      open = drain(out_, out_buf_);
    }
  }

  // Everything the child wrote to stderr so far (as far as read).
  const std::string& err() const { return err_buf_; }
  // Reads what stderr holds now, without waiting.
  void drain_stderr() { (void)drain(err_, err_buf_); }
  // Reads stderr until `text` appears at or after offset `from` (true), or EOF / the deadline
  // (false). What was read stays in err().
  bool wait_for_stderr(const std::string& text, Timeout timeout, std::size_t from = 0) {
    const std::int64_t end = timeout.deadline_ns();
    for (bool open = err_ >= 0;;) {
      if (err_buf_.find(text, from) != std::string::npos) return true;
      if (!open || !wait_readable(err_, end)) return false;
      open = drain(err_, err_buf_);
    }
  }

  // Waits for the exit, reading the pipes meanwhile (killed after the deadline): the exit code,
  // or -1 (killed, or ended by a signal).
  int wait_exit(Timeout timeout) {
    const std::int64_t end = timeout.deadline_ns();
    int status = 0;
    while (pid_ > 0) {
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        drain_stderr();
        if (out_ >= 0) (void)drain(out_, out_buf_);
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      if (util::monotonic_now_ns() > end) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        pid_ = -1;
        return -1;
      }
      drain_stderr();
      if (out_ >= 0) (void)drain(out_, out_buf_);
      pollfd p[2] = {{err_, POLLIN, 0}, {out_, POLLIN, 0}};
      poll(p, 2, 5);
    }
    return -1;
  }

  // Writes `input`, closes stdin, collects stdout and stderr until both close and the child
  // exits (killed after the deadline).
  Result finish(const std::string& input, Timeout timeout) {
    const std::int64_t end = timeout.deadline_ns();
    std::size_t written = 0;
    if (input.empty()) close_stdin();
    bool out_open = out_ >= 0, err_open = err_ >= 0;
    while (out_open || err_open) {
      const std::int64_t left_ms = (end - util::monotonic_now_ns()) / 1'000'000;
      if (left_ms <= 0) break;
      pollfd p[3] = {
          {out_open ? out_ : -1, POLLIN, 0}, {err_open ? err_ : -1, POLLIN, 0}, {in_, POLLOUT, 0}};
      if (poll(p, 3, static_cast<int>(left_ms)) <= 0) break;
      if (p[0].revents != 0) out_open = drain(out_, out_buf_);
      if (p[1].revents != 0) err_open = drain(err_, err_buf_);
      if (in_ >= 0 && p[2].revents != 0) {
        const ssize_t n = write(in_, input.data() + written, input.size() - written);
        if (n > 0) written += static_cast<std::size_t>(n);
        if (n <= 0 || written == input.size()) close_stdin();
      }
    }
    close_stdin();
    Result r;
    r.exit_code = wait_exit(static_cast<double>(end - util::monotonic_now_ns()) * 1e-9);
    r.out = std::move(out_buf_);
    r.err = std::move(err_buf_);
    out_buf_.clear();
    err_buf_.clear();
    return r;
  }

 private:
  // Waits until fd is readable or the deadline (false).
  static bool wait_readable(int fd, std::int64_t end) {
    const std::int64_t left_ms = (end - util::monotonic_now_ns()) / 1'000'000;
    if (left_ms < 0) return false;
    pollfd p{fd, POLLIN, 0};
    return poll(&p, 1, static_cast<int>(left_ms)) > 0;
  }
  // Appends what fd holds now; false at EOF (or an error other than "nothing yet").
  static bool drain(int fd, std::string& to) {
    if (fd < 0) return false;
    char buf[4096];
    for (;;) {
      const ssize_t n = read(fd, buf, sizeof buf);
      if (n > 0) {
        to.append(buf, static_cast<std::size_t>(n));
        continue;
      }
      return n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK);
    }
  }

  pid_t pid_ = -1;
  int in_ = -1, out_ = -1, err_ = -1;
  std::string out_buf_, err_buf_;
};

using RunResult = Subprocess::Result;

// Runs argv[0] with argv to completion (killed after the deadline), `input` on its stdin.
inline RunResult run_program(const std::vector<std::string>& argv, Timeout timeout = 30.0,
                             const std::string& input = "") {
  Subprocess p;
  if (!p.start(argv)) return {};
  return p.finish(input, timeout);
}

// The same, written as path and arguments (argv[0] is path).
inline RunResult run_program(const std::string& path, const std::vector<std::string>& args,
                             const std::string& input = {}, Timeout timeout = 20.0) {
  std::vector<std::string> argv = {path};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_program(argv, timeout, input);
}

}  // namespace jointd::test
