#pragma once
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "cpm/hex.hpp"
#include "cpm/model_support.hpp"

namespace cpm::testkit {

inline Bytes read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot open " + path);
  return Bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

inline Bytes interop(const std::string& name) { return read_file(std::string(CPM_INTEROP_DIR) + "/" + name); }

inline std::string hex(const Bytes& b) { return to_hex(b); }

}  // namespace cpm::testkit
