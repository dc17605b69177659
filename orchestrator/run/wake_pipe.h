// The pipe that ends a backend's poll() early: Backend::wake() writes a byte to it from any
// thread, and the poll watches its read end among its other descriptors.
#pragma once

namespace twinmix::orchestrator {

class WakePipe {
 public:
  WakePipe();  // throws BackendError when no pipe can be made
  ~WakePipe();
  WakePipe(const WakePipe&) = delete;
  WakePipe& operator=(const WakePipe&) = delete;

  int read_fd() const { return fds_[0]; }
  // Any thread. A full pipe is awake already.
  void wake() const;
  // Empties it after the poll saw it readable.
  void drain() const;

 private:
  int fds_[2] = {-1, -1};
};

}  // namespace twinmix::orchestrator
