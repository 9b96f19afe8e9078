// The gcc build's driver of a fuzz target: runs LLVMFuzzerTestOneInput over every file of
// the given folders (or files), so that ctest replays the corpus without clang. `DATA:<sub>`
// names ${PERSPECTA_DATA}/<sub>. Exit 77 (ctest: skipped) when no input exists.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "perspecta/data.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::vector<fs::path> inputs;
  std::string looked;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    const fs::path p = arg.rfind("DATA:", 0) == 0 ? perspecta::data_path(arg.substr(5)) : fs::path(arg);
    looked += " " + p.string();
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) {
      inputs.push_back(p);
    } else if (fs::is_directory(p, ec)) {
      for (fs::recursive_directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec))
        if (it->is_regular_file(ec)) inputs.push_back(it->path());
    }
  }
  std::sort(inputs.begin(), inputs.end());
  if (inputs.empty()) {
    std::printf("no corpus input in:%s (run fuzz/make_corpus, or set PERSPECTA_DATA)\n", looked.c_str());
    return 77;
  }
  double slowest = 0;
  std::string slowest_name;
  for (const fs::path& f : inputs) {
    std::ifstream in(f, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto t0 = std::chrono::steady_clock::now();
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s > slowest) slowest = s, slowest_name = f.string();
  }
  std::printf("replayed %zu inputs from:%s; slowest %.3f s (%s)\n", inputs.size(), looked.c_str(), slowest,
              slowest_name.c_str());
  return 0;
}
