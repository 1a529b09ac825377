// tests/fuzz/replay_main.cpp — main() for a fuzz target without libFuzzer: runs the target once on
// every file named (or every file of every directory named), so that the seed corpus and the
// regression inputs run in the ordinary host build's ctest. Dot files are skipped.
// SPDX-License-Identifier: Apache-2.0
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

int runFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "replay: cannot read %s\n", path.c_str());
    return 1;
  }
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int failures = 0;
  int inputs = 0;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path path(argv[i]);
    if (std::filesystem::is_directory(path)) {
      for (const auto& entry : std::filesystem::directory_iterator(path)) {
        // Dot files (.gitkeep) only keep an empty directory in git.
        if (entry.is_regular_file() && entry.path().filename().string()[0] != '.') {
          failures += runFile(entry.path());
          ++inputs;
        }
      }
    } else {
      failures += runFile(path);
      ++inputs;
    }
  }
  std::printf("replay: %d inputs ran\n", inputs);
  return failures == 0 && inputs > 0 ? 0 : 1;
}
