#pragma once
// Whole-file reads for certificates, keys and token files: the one place the rpc helpers read
// a small file. Returns "" when the file cannot be read (callers report which path failed).

#include <fstream>
#include <sstream>
#include <string>

namespace negrasp::rpc {

inline std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace negrasp::rpc
