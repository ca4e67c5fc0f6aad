#include "io.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <new>
#include <thread>

namespace cpm::tools {

namespace {

std::string reason(int err) { return std::strerror(err); }

std::string size_text(std::size_t n) {
  return n % (std::size_t{1} << 30) == 0 ? std::to_string(n >> 30) + " GiB" : std::to_string(n >> 20) + " MiB";
}

int remaining_ms(std::chrono::steady_clock::time_point deadline) {
  auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
  return left.count() > 0 ? static_cast<int>(left.count()) : 0;
}

// A FIFO opened O_NONBLOCK: read(2) gives EAGAIN while a writer has it open but has written
// nothing, 0 while no writer has it open (a writer blocked in open(2) counts as one). Waits
// up to kFifoWaitSeconds for a writer; poll(2) wakes when one writes (POLLIN) or opens and
// closes it again (POLLHUP).
bool await_fifo_writer(int fd, std::string& head, std::string& error) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kFifoWaitSeconds);
  bool hung_up = false;
  char buf[4096];
  for (;;) {
    ssize_t n = ::read(fd, buf, sizeof buf);
    if (n > 0) {
      head.assign(buf, static_cast<std::size_t>(n));
      return true;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;  // a writer, nothing written yet
    if (n < 0) {
      error = "read error: " + reason(errno);
      return false;
    }
    if (hung_up) return true;  // a writer came and went without writing: empty
    pollfd p{fd, POLLIN, 0};
    int r = ::poll(&p, 1, remaining_ms(deadline));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) {
      error = "poll: " + reason(errno);
      return false;
    }
    if (r == 0) {
      error = "a FIFO that no writer opened within " + std::to_string(kFifoWaitSeconds) + " s";
      return false;
    }
    if (p.revents & POLLHUP) hung_up = true;
  }
}

}  // namespace

void ignore_output_signals() {
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGXFSZ, SIG_IGN);
}

int open_input(const std::string& name, std::string& head, std::string& error) {
  head.clear();
  if (name == "-") return 0;
  // O_NONBLOCK: opening a FIFO would otherwise wait for a writer, forever if none comes.
  int fd = ::open(name.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    error = "cannot open: " + reason(errno);
    return -1;
  }
  struct stat st {};
  bool ok = true;
  if (::fstat(fd, &st) != 0) {
    error = "cannot open: " + reason(errno);
    ok = false;
  } else if (S_ISDIR(st.st_mode)) {
    error = "is a directory";
    ok = false;
  } else if (S_ISBLK(st.st_mode)) {
    error = "is a block device, not a file";
    ok = false;
  } else if (S_ISSOCK(st.st_mode)) {
    error = "is a socket, not a file";
    ok = false;
  } else if (S_ISFIFO(st.st_mode)) {
    ok = await_fifo_writer(fd, head, error);
  }
  if (ok) {
    int flags = ::fcntl(fd, F_GETFL);
    if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) < 0) {
      error = "cannot open: " + reason(errno);
      ok = false;
    }
  }
  if (!ok) {
    ::close(fd);
    return -1;
  }
  return fd;
}

bool read_rest(int fd, std::string& data, std::size_t max, std::string& error) {
  try {
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
      if (static_cast<std::size_t>(st.st_size) > max) {
        error = "larger than " + size_text(max);
        return false;
      }
      data.reserve(static_cast<std::size_t>(st.st_size));
    }
    char buf[65536];
    for (;;) {
      ssize_t n = ::read(fd, buf, sizeof buf);
      if (n == 0) return true;
      if (n < 0) {
        if (errno == EINTR) continue;
        error = "read error: " + reason(errno);
        return false;
      }
      if (data.size() + static_cast<std::size_t>(n) > max) {
        error = "larger than " + size_text(max) + " (an endless device?)";
        return false;
      }
      data.append(buf, static_cast<std::size_t>(n));
    }
  } catch (const std::bad_alloc&) {
    std::string().swap(data);
    error = "too large to hold in memory";
    return false;
  }
}

std::optional<std::string> read_all(const std::string& name, std::string& error, std::size_t max) {
  std::string data;
  int fd = open_input(name, data, error);
  if (fd < 0) return std::nullopt;
  bool ok = read_rest(fd, data, max, error);
  if (name != "-") ::close(fd);
  if (!ok) return std::nullopt;
  return data;
}

namespace {
struct Replay {
  std::string prefix;
  std::size_t pos = 0;
  int fd = 0;
  bool close_fd = false;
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
    ssize_t n = ::read(r->fd, buf, size);
    if (n >= 0 || errno != EINTR) return n;
  }
}
int replay_close(void* cookie) {
  auto* r = static_cast<Replay*>(cookie);
  int rc = r->close_fd ? ::close(r->fd) : 0;
  delete r;
  return rc;
}
std::FILE* replay(int fd, bool close_fd, std::string prefix) {
  cookie_io_functions_t io{};
  io.read = replay_read;
  io.close = replay_close;
  auto* r = new Replay{std::move(prefix), 0, fd, close_fd};
  std::FILE* f = fopencookie(r, "r", io);
  if (!f) {
    if (close_fd) ::close(fd);
    delete r;
  }
  return f;
}
}  // namespace

std::FILE* stdin_with_prefix(std::string prefix) { return replay(0, false, std::move(prefix)); }

std::FILE* input_file(int fd, std::string head) {
  // A regular file goes back to its start: libpcap then sees a plain file (its size, its offset).
  struct stat st {};
  if (head.empty() || (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && ::lseek(fd, 0, SEEK_SET) == 0)) {
    std::FILE* f = ::fdopen(fd, "rb");
    if (!f) ::close(fd);
    return f;
  }
  return replay(fd, true, std::move(head));
}

bool write_stdout(std::string_view data, std::string& error) {
  // The first failure's errno (ENOSPC shows at the flush when the data fits stdio's buffer).
  int err = 0;
  bool ok = std::fwrite(data.data(), 1, data.size(), stdout) == data.size();
  if (!ok) err = errno;
  if (std::fflush(stdout) != 0) {
    if (ok) err = errno;
    ok = false;
  }
  if (ok) return true;
  error = err == EPIPE ? std::string() : "standard output: " + reason(err);
  return false;
}

AtomicFile::~AtomicFile() {
  if (file_) std::fclose(file_);
  if (!temp_.empty()) ::unlink(temp_.c_str());
}

bool AtomicFile::open(const std::string& path, std::string& error) {
  path_ = path;
  struct stat st {
  }, target{};
  if (::lstat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    // Not a plain file: a symlink (a rename would replace the link, not what it points to),
    // a device (/dev/null, /dev/full; a rename would put a file in its place), a FIFO. It is
    // opened and written in place, as a shell's > does. A directory is refused.
    const bool exists = ::stat(path.c_str(), &target) == 0;
    if (exists && S_ISDIR(target.st_mode)) {
      error = path + ": is a directory";
      return false;
    }
    // O_NONBLOCK: a FIFO with no reader gives ENXIO instead of waiting forever; one is
    // waited for up to kFifoWaitSeconds.
    const bool fifo = exists && S_ISFIFO(target.st_mode);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kFifoWaitSeconds);
    int fd;
    while ((fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NONBLOCK | O_NOCTTY | O_CLOEXEC, 0666)) < 0 &&
           errno == ENXIO && fifo && remaining_ms(deadline) > 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (fd < 0) {
      error = path + (errno == ENXIO && fifo
                          ? ": a FIFO that no reader opened within " + std::to_string(kFifoWaitSeconds) + " s"
                          : ": cannot open: " + reason(errno));
      return false;
    }
    int flags = ::fcntl(fd, F_GETFL);
    if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    file_ = ::fdopen(fd, "wb");
    if (!file_) {
      error = path + ": " + reason(errno);
      ::close(fd);
      return false;
    }
    return true;
  }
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
  // The first failure's errno: fclose() after a failed fflush() may succeed and change it.
  // Written in place (no temporary file): nothing to fsync (a device or FIFO cannot).
  int err = 0;
  if (std::fflush(file_) != 0)
    err = errno;
  else if (!temp_.empty() && ::fsync(::fileno(file_)) != 0)
    err = errno;
  if (std::fclose(file_) != 0 && err == 0) err = errno;
  file_ = nullptr;
  if (err != 0) {
    error = path_ + ": write error: " + std::strerror(err);
    return false;
  }
  if (temp_.empty()) return true;
  if (::rename(temp_.c_str(), path_.c_str()) != 0) {
    error = path_ + ": cannot rename the temporary file into place: " + std::strerror(errno);
    return false;
  }
  temp_.clear();
  return true;
}

bool is_hex_text(std::string_view data) {
  return data.find_first_not_of("0123456789abcdefABCDEF \t\r\n") == std::string_view::npos &&
         data.find_first_of("0123456789abcdefABCDEF") != std::string_view::npos;
}

}  // namespace cpm::tools
