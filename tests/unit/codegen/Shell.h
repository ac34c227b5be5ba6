// Runs a shell command for the tests that build and run programs.
#pragma once

#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace imagin::test {

// The command's exit status (-1 when it did not exit normally); its stdout in `out`.
inline int shell(const std::string &command, std::string &out) {
  out.clear();
  FILE *p = popen(command.c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace imagin::test
