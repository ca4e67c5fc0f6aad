#pragma once
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "cpm/model_support.hpp"

namespace cpm::testkit {

inline Bytes read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot open " + path);
  return Bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

inline Bytes interop(const std::string& name) { return read_file(std::string(CPM_INTEROP_DIR) + "/" + name); }

inline std::string hex(const Bytes& b) {
  static const char* d = "0123456789abcdef";
  std::string s;
  for (auto x : b) {
    s += d[x >> 4];
    s += d[x & 15];
  }
  return s;
}

}  // namespace cpm::testkit
