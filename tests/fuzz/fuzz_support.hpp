// Shared by the libFuzzer targets: the readers under test take file names, so each input is
// written to a file in a private directory made once per process (under /dev/shm when present,
// so an execution costs no disk write). Nothing here is part of the engine.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace owb::fuzz {

/// The process's scratch directory, made on the first call (aborts when it cannot be made: a
/// fuzzer that cannot write its input tests nothing).
inline const std::string& ScratchDir() {
  static const std::string dir = [] {
    std::string pattern = (access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp");
    pattern += "/owb_fuzz_XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("owb fuzz: mkdtemp");
      std::abort();
    }
    return pattern;
  }();
  return dir;
}

/// Writes `size` bytes to ScratchDir()/name and returns the full path.
inline std::string WriteScratch(const std::string& name, const void* data, std::size_t size) {
  std::string path = ScratchDir() + "/" + name;  // not const: returned
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) {
    std::perror("owb fuzz: write");
    std::abort();
  }
  return path;
}

}  // namespace owb::fuzz
