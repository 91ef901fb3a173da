#pragma once
// Runs the lgc-bench executable as a user would (stdout and stderr together) for the CLI tests.
// A run killed by a signal reports 128 + the signal, as a shell would, so a crash never looks
// like an exit code.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace bench_test {

struct CliResult {
  int code;
  std::string output;
};

inline CliResult bench_cli(const std::string& args) {
  const std::string cmd = std::string(LGCB_BENCH_EXE) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), out};
}

}  // namespace bench_test
