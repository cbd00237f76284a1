#pragma once
// Runs the bhadyn executable of this build (BHADYN_BINARY) with `args`, the shipped tool library
// and stderr discarded; returns its stdout and sets `rc` to its exit code (-1 if it did not start).

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <memory>
#include <string>

namespace bhadyn::test_support {

inline std::string run_bhadyn(const std::string& args, int& rc) {
  const std::string cmd = "BHADYN_TOOL_LIBRARY=" BHADYN_SOURCE_DIR "/tool_library " +
                          std::string(BHADYN_BINARY) + " " + args + " 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf{};
  while (pipe && fgets(buf.data(), buf.size(), pipe.get()) != nullptr)
    out += buf.data();
  rc = pipe ? WEXITSTATUS(pclose(pipe.release())) : -1;
  return out;
}

}  // namespace bhadyn::test_support
