// A stand-in for libFuzzer's main() when the fuzz targets are built with GCC (the normal build):
// runs LLVMFuzzerTestOneInput on every file of the corpus directories given on the command line,
// then on `--mutations=N` deterministic mutations of them (bit flips, truncations, splices,
// random bytes). Under clang with -DNEGRASP_FUZZ=ON the real libFuzzer main is linked instead.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char** argv) {
  int mutations = 2000;
  std::vector<std::string> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--mutations=", 0) == 0) {
      mutations = std::atoi(arg.c_str() + 12);
      continue;
    }
    for (const auto& entry : std::filesystem::directory_iterator(arg)) {
      std::ifstream in(entry.path(), std::ios::binary);
      std::stringstream ss;
      ss << in.rdbuf();
      inputs.push_back(ss.str());
    }
  }
  if (inputs.empty()) inputs.push_back("");
  for (const std::string& s : inputs) {
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(s.data()), s.size());
  }
  std::mt19937_64 rng(12345);
  for (int m = 0; m < mutations; ++m) {
    std::string s = inputs[rng() % inputs.size()];
    const int kind = static_cast<int>(rng() % 5);
    if (kind == 0 && !s.empty()) {
      for (int k = 0; k < 8; ++k) s[rng() % s.size()] ^= static_cast<char>(1u << (rng() % 8));
    } else if (kind == 1 && !s.empty()) {
      s.resize(rng() % s.size());
    } else if (kind == 2) {
      const std::string& other = inputs[rng() % inputs.size()];
      s = s.substr(0, s.empty() ? 0 : rng() % s.size()) +
          other.substr(other.empty() ? 0 : rng() % other.size());
    } else if (kind == 3) {
      std::string noise(rng() % 256, '\0');
      for (char& c : noise) c = static_cast<char>(rng());
      s.insert(s.empty() ? 0 : rng() % s.size(), noise);
    } else if (!s.empty()) {
      // Replace a digit run with a huge or negative number (count fields of PLY/OBJ).
      const size_t at = rng() % s.size();
      s.replace(at, std::min<size_t>(4, s.size() - at), (rng() % 2) ? "-1" : "99999999999");
    }
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(s.data()), s.size());
  }
  std::cout << "fuzz driver: " << inputs.size() << " corpus inputs and " << mutations
            << " mutations ran without a crash\n";
  return 0;
}
