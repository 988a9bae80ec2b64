// A forked child tells its parent it is ready (its socket bound) through a pipe: the parent
// waits for that fact instead of sleeping for a guessed start-up time.
#pragma once

#include <poll.h>
#include <unistd.h>

#include <chrono>

namespace jointd::test {

class ReadyPipe {
 public:
  ReadyPipe() { ok_ = pipe(fd_) == 0; }
  ~ReadyPipe() {
    for (int& f : fd_)
      if (f >= 0) close(f);
  }
  ReadyPipe(const ReadyPipe&) = delete;
  ReadyPipe& operator=(const ReadyPipe&) = delete;

  bool ok() const { return ok_; }
  // The child's end: write once when ready (then the child may _exit; a failed child closes it).
  int write_end() const { return fd_[1]; }
  static void signal(int fd) {
    if (fd < 0) return;
    const char c = 'r';
    (void)!write(fd, &c, 1);
  }
  // The parent: true once the child signalled, false on EOF (it exited) or after the timeout.
  bool wait(std::chrono::milliseconds timeout) {
    if (fd_[1] >= 0) {  // the parent's copy of the write end: closed, so a dead child is EOF
      close(fd_[1]);
      fd_[1] = -1;
    }
    pollfd p{fd_[0], POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return false;
    char c = 0;
    return read(fd_[0], &c, 1) == 1;
  }

 private:
  int fd_[2] = {-1, -1};
  bool ok_ = false;
};

}  // namespace jointd::test
