// Replays a fuzzer's seed corpus and its regressions (fuzz/regressions/<corpus>-*) through the
// fuzzer's own LLVMFuzzerTestOneInput, in the ordinary build (no clang, no libFuzzer): the
// invariants it checks abort the test. Usage: <replay> <fuzz dir> <corpus name>.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s FUZZ_DIR CORPUS\n", argv[0]);
    return 2;
  }
  const fs::path root(argv[1]);
  const std::string corpus = argv[2];
  std::vector<fs::path> files;
  if (fs::exists(root / "corpus" / corpus)) {
    for (const auto& e : fs::directory_iterator(root / "corpus" / corpus))
      files.push_back(e.path());
  }
  if (fs::exists(root / "regressions")) {
    for (const auto& e : fs::directory_iterator(root / "regressions")) {
      if (e.path().filename().string().rfind(corpus + "-", 0) == 0) files.push_back(e.path());
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "no inputs for %s under %s\n", corpus.c_str(), root.c_str());
    return 1;
  }
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
    std::printf("ok %s (%zu bytes)\n", f.filename().c_str(), bytes.size());
  }
  return 0;
}
