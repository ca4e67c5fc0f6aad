#include "io.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>

namespace cpm::tools {

std::optional<std::string> read_all(const std::string& name, std::string& error) {
  std::string data;
  if (name == "-") {
    data.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
    if (std::cin.bad()) {
      error = "read error on standard input";
      return std::nullopt;
    }
    return data;
  }
  std::ifstream f(name, std::ios::binary);
  if (!f) {
    error = std::string("cannot open: ") + std::strerror(errno);
    return std::nullopt;
  }
  data.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  if (f.bad()) {
    error = "read error";
    return std::nullopt;
  }
  return data;
}

bool is_capture_magic(std::span<const unsigned char> h) {
  if (h.size() < 4) return false;
  auto m = [&](unsigned a, unsigned b, unsigned c, unsigned d) { return h[0] == a && h[1] == b && h[2] == c && h[3] == d; };
  return m(0xd4, 0xc3, 0xb2, 0xa1) || m(0xa1, 0xb2, 0xc3, 0xd4) ||  // pcap, microseconds
         m(0x4d, 0x3c, 0xb2, 0xa1) || m(0xa1, 0xb2, 0x3c, 0x4d) ||  // pcap, nanoseconds
         m(0x0a, 0x0d, 0x0d, 0x0a);                                  // pcapng section header block
}

namespace {
struct Replay {
  std::string prefix;
  std::size_t pos = 0;
};
ssize_t replay_read(void* cookie, char* buf, size_t size) {
  auto* r = static_cast<Replay*>(cookie);
  if (r->pos < r->prefix.size()) {
    size_t n = std::min(size, r->prefix.size() - r->pos);
    std::memcpy(buf, r->prefix.data() + r->pos, n);
    r->pos += n;
    return static_cast<ssize_t>(n);
  }
  for (;;) {
    ssize_t n = ::read(0, buf, size);
    if (n >= 0 || errno != EINTR) return n;
  }
}
int replay_close(void* cookie) {
  delete static_cast<Replay*>(cookie);
  return 0;
}
}  // namespace

std::FILE* stdin_with_prefix(std::string prefix) {
  cookie_io_functions_t io{};
  io.read = replay_read;
  io.close = replay_close;
  return fopencookie(new Replay{std::move(prefix), 0}, "r", io);
}

AtomicFile::~AtomicFile() {
  if (file_) std::fclose(file_);
  if (!temp_.empty()) ::unlink(temp_.c_str());
}

bool AtomicFile::open(const std::string& path, std::string& error) {
  path_ = path;
  std::string templ = path + ".tmp-XXXXXX";
  int fd = ::mkstemp(templ.data());
  if (fd < 0) {
    error = path + ": cannot create a temporary file beside it: " + std::strerror(errno);
    return false;
  }
  temp_ = templ;
  // mkstemp makes the file 0600; give it the permissions a new file would get.
  mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    ::close(fd);
    error = path + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

bool AtomicFile::commit(std::string& error) {
  bool ok = std::fflush(file_) == 0 && ::fsync(::fileno(file_)) == 0;
  ok = (std::fclose(file_) == 0) && ok;
  file_ = nullptr;
  if (!ok) {
    error = path_ + ": write error: " + std::strerror(errno);
    return false;
  }
  if (::rename(temp_.c_str(), path_.c_str()) != 0) {
    error = path_ + ": cannot rename the temporary file into place: " + std::strerror(errno);
    return false;
  }
  temp_.clear();
  return true;
}

}  // namespace cpm::tools
