// llvmpipe timed in a child process of the demo: llvmpipe reads
// LP_NUM_THREADS once, when it makes its screen, so each thread count
// needs its own process; and the child draws one frame when asked, so that
// its frames alternate with lanevm's and both see the same noise.
#pragma once

#include <string>
#include <sys/types.h>
#include <vector>

#include "Scene.h"

namespace demo {

class MesaProcess {
 public:
  // Runs `command` (this program and the arguments that make it
  // serveMesaFrames) with LP_NUM_THREADS set to `threads`.
  MesaProcess(const std::vector<std::string>& command, unsigned threads);
  ~MesaProcess();
  MesaProcess(const MesaProcess&) = delete;
  MesaProcess& operator=(const MesaProcess&) = delete;
  // Waits for the child's first frame; false with the reason it gave.
  bool ready(std::string& renderer, std::string& error);
  // One frame in the child, from the clear to glFinish: its milliseconds,
  // or a negative number if the child has failed.
  double frame();

 private:
  bool readLine(std::string& line);
  pid_t pid_ = -1;
  int toChild_ = -1, fromChild_ = -1;
  std::string buffered_;
};

// The child's side, on stdin and stdout: the scene opened on Mesa and a
// first frame drawn (it compiles the shaders' variants), then "ready
// RENDERER" or "failed REASON"; then a frame for each line read, answered
// with its milliseconds. Returns the exit status.
int serveMesaFrames(const Scene& scene);

}  // namespace demo
