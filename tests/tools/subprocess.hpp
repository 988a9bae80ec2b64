// Runs a program as a child process over pipes, for end-to-end tests of the command-line tools.
// POSIX only; every wait has a deadline so a hung child fails the test instead of stalling it.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace jointd::test {

class Subprocess {
 public:
  // Starts `path` with `args` (argv[0] is path), stdin/stdout/stderr connected to pipes.
  Subprocess(const std::string& path, const std::vector<std::string>& args) {
    int in[2], out[2], err[2];
    if (pipe2(in, O_CLOEXEC) != 0 || pipe2(out, O_CLOEXEC) != 0 || pipe2(err, O_CLOEXEC) != 0) {
      throw std::runtime_error("pipe2 failed");
    }
    std::vector<std::string> words = {path};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      dup2(in[0], 0);
      dup2(out[1], 1);
      dup2(err[1], 2);
      execv(path.c_str(), argv.data());
      _exit(127);
    }
    close(in[0]);
    close(out[1]);
    close(err[1]);
    in_ = in[1];
    out_ = out[0];
    err_ = err[0];
    signal(SIGPIPE, SIG_IGN);  // a child that exits early must not kill the test
  }
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;
  ~Subprocess() {
    close_stdin();
    if (out_ >= 0) close(out_);
    if (err_ >= 0) close(err_);
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

  bool write_stdin(const std::string& text) {
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t n = write(in_, text.data() + done, text.size() - done);
      if (n <= 0) return false;
      done += static_cast<std::size_t>(n);
    }
    return true;
  }
  // SIGINT as Ctrl-C would send it, SIGTERM as systemd would.
  void send_signal(int sig) {
    if (pid_ > 0 && !exited_) kill(pid_, sig);
  }
  void close_stdin() {
    if (in_ >= 0) close(in_);
    in_ = -1;
  }

  // One line from the child's stdout (without '\n'), or nullopt on EOF or after timeout.
  std::optional<std::string> read_line(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      const std::size_t nl = out_buf_.find('\n');
      if (nl != std::string::npos) {
        std::string line = out_buf_.substr(0, nl);
        out_buf_.erase(0, nl + 1);
        return line;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
      pollfd p{out_, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left.count())) <= 0) return std::nullopt;
      char buf[4096];
      const ssize_t n = read(out_, buf, sizeof buf);
      if (n <= 0) return std::nullopt;
      out_buf_.append(buf, static_cast<std::size_t>(n));
    }
  }

  // Reads the child's stderr until `text` appears (true) or EOF / timeout (false); what was
  // read stays for finish().
  bool wait_for_stderr(const std::string& text, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (err_buf_.find(text) == std::string::npos) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return false;
      pollfd p{err_, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left.count())) <= 0) return false;
      char buf[4096];
      const ssize_t n = read(err_, buf, sizeof buf);
      if (n <= 0) return false;
      err_buf_.append(buf, static_cast<std::size_t>(n));
    }
    return true;
  }

  struct Result {
    int exit_code = -1;  // -1: killed after the timeout or by a signal
    std::string out;
    std::string err;
  };

  // Writes `input`, closes stdin, collects stdout and stderr until the child exits.
  Result finish(const std::string& input, std::chrono::milliseconds timeout) {
    Result r;
    r.out = std::move(out_buf_);
    out_buf_.clear();
    r.err = std::move(err_buf_);
    err_buf_.clear();
    std::size_t written = 0;
    if (input.empty()) close_stdin();
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    bool out_open = true, err_open = true;
    while (out_open || err_open) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) break;
      pollfd p[3] = {
          {out_open ? out_ : -1, POLLIN, 0}, {err_open ? err_ : -1, POLLIN, 0}, {in_, POLLOUT, 0}};
      if (poll(p, 3, static_cast<int>(left.count())) <= 0) break;
      char buf[4096];
      if (p[0].revents != 0) {
        const ssize_t n = read(out_, buf, sizeof buf);
        if (n <= 0)
          out_open = false;
        else
          r.out.append(buf, static_cast<std::size_t>(n));
      }
      if (p[1].revents != 0) {
        const ssize_t n = read(err_, buf, sizeof buf);
        if (n <= 0)
          err_open = false;
        else
          r.err.append(buf, static_cast<std::size_t>(n));
      }
      if (in_ >= 0 && p[2].revents != 0) {
        const ssize_t n = write(in_, input.data() + written, input.size() - written);
        if (n <= 0) {
          close_stdin();
        } else {
          written += static_cast<std::size_t>(n);
          if (written == input.size()) close_stdin();
        }
      }
    }
    close_stdin();
    int status = 0;
    for (;;) {
      const pid_t w = waitpid(pid_, &status, WNOHANG);
      if (w == pid_) break;
      if (std::chrono::steady_clock::now() > deadline) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        exited_ = true;
        return r;
      }
      usleep(1000);
    }
    exited_ = true;
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    return r;
  }

 private:
  pid_t pid_ = -1;
  int in_ = -1, out_ = -1, err_ = -1;
  bool exited_ = false;
  std::string out_buf_, err_buf_;
};

// Runs a program to completion with the given stdin.
inline Subprocess::Result run_program(
    const std::string& path, const std::vector<std::string>& args, const std::string& input = {},
    std::chrono::milliseconds timeout = std::chrono::seconds(20)) {
  Subprocess p(path, args);
  return p.finish(input, timeout);
}

}  // namespace jointd::test
