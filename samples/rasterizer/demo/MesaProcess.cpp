#include "MesaProcess.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "MesaRender.h"

extern char** environ;

namespace demo {

MesaProcess::MesaProcess(const std::vector<std::string>& command, unsigned threads) {
  signal(SIGPIPE, SIG_IGN);  // a child that dies makes write() fail, not this process
  int in[2], out[2];
  if (pipe(in) != 0) return;
  if (pipe(out) != 0) {
    close(in[0]);
    close(in[1]);
    return;
  }
  std::vector<std::string> environment;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "LP_NUM_THREADS=", 15) != 0) environment.emplace_back(*e);
  environment.push_back("LP_NUM_THREADS=" + std::to_string(threads));
  std::vector<char*> argv, envp;
  for (const std::string& a : command) argv.push_back(const_cast<char*>(a.c_str()));
  for (const std::string& e : environment) envp.push_back(const_cast<char*>(e.c_str()));
  argv.push_back(nullptr);
  envp.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  for (int fd : {in[0], in[1], out[0], out[1]}) posix_spawn_file_actions_addclose(&actions, fd);
  if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), envp.data()) != 0) pid_ = -1;
  posix_spawn_file_actions_destroy(&actions);
  close(in[0]);
  close(out[1]);
  toChild_ = in[1];
  fromChild_ = out[0];
}

MesaProcess::~MesaProcess() {
  if (toChild_ >= 0) close(toChild_);  // the child's stdin ends, and so does it
  if (fromChild_ >= 0) close(fromChild_);
  if (pid_ > 0) waitpid(pid_, nullptr, 0);
}

bool MesaProcess::readLine(std::string& line) {
  for (;;) {
    if (const size_t end = buffered_.find('\n'); end != std::string::npos) {
      line = buffered_.substr(0, end);
      buffered_.erase(0, end + 1);
      return true;
    }
    char chunk[256];
    const ssize_t n = fromChild_ >= 0 ? read(fromChild_, chunk, sizeof chunk) : -1;
    if (n <= 0) return false;
    buffered_.append(chunk, size_t(n));
  }
}

bool MesaProcess::ready(std::string& renderer, std::string& error) {
  std::string line;
  if (pid_ <= 0 || !readLine(line)) {
    error = "the Mesa process did not start";
    return false;
  }
  if (line.rfind("ready ", 0) == 0) {
    renderer = line.substr(6);
    return true;
  }
  error = line.rfind("failed ", 0) == 0 ? line.substr(7) : line;
  return false;
}

double MesaProcess::frame() {
  std::string line;
  if (toChild_ < 0 || write(toChild_, "\n", 1) != 1 || !readLine(line)) return -1;
  return std::atof(line.c_str());
}

int serveMesaFrames(const Scene& scene) {
  std::string error;
  std::unique_ptr<MesaScene> mesa = MesaScene::open(scene, error);
  if (!mesa) {
    std::printf("failed %s\n", error.c_str());
    std::fflush(stdout);
    return 1;
  }
  mesa->draw();
  std::printf("ready %s\n", mesa->renderer().c_str());
  std::fflush(stdout);
  for (int c; (c = std::getchar()) != EOF;) {
    if (c != '\n') continue;
    const auto start = std::chrono::steady_clock::now();
    mesa->draw();
    std::printf("%.4f\n", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace demo
