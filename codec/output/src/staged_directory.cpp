#include "cpm/output/staged_directory.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace cpm::output {

namespace fs = std::filesystem;

StagedDirectory::StagedDirectory(fs::path dir, std::string who) : dir_(std::move(dir)), who_(std::move(who)) {
  std::error_code ec;
  // The directories this run makes, outermost last, so that a failed run can take them away.
  for (fs::path p = dir_; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created_.push_back(p);
    if (p == p.parent_path()) break;
  }
  fs::create_directories(dir_, ec);
  if (!ec && !fs::is_directory(dir_, ec)) ec = std::make_error_code(std::errc::not_a_directory);
  auto fail = [&](const std::string& what) {
    std::error_code ignore;
    for (const auto& p : created_) fs::remove(p, ignore);  // only empty directories go
    throw std::runtime_error(who_ + ": " + dir_.string() + ": " + what + ": " + ec.message());
  };
  if (ec) fail("cannot create the output directory");
  tmp_ = dir_ / ("." + std::to_string(::getpid()) + ".staging");
  fs::remove_all(tmp_, ec);
  if (!fs::create_directory(tmp_, ec) || ec) {
    if (!ec) ec = std::make_error_code(std::errc::file_exists);
    fail("cannot write into the output directory");
  }
}

StagedDirectory::~StagedDirectory() {
  std::error_code ignore;
  fs::remove_all(tmp_, ignore);
  if (!committed_)
    for (const auto& p : created_) fs::remove(p, ignore);
}

fs::path StagedDirectory::path(const std::string& name) {
  if (std::find(names_.begin(), names_.end(), name) == names_.end()) names_.push_back(name);
  return tmp_ / name;
}

void StagedDirectory::write(const std::string& name, std::string_view content) {
  const auto p = path(name);
  errno = 0;
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  if (f) f.write(content.data(), static_cast<std::streamsize>(content.size()));
  if (f) f.close();
  const int err = errno;  // why, when the stream failed in a system call (a full disk, a file size limit)
  if (!f)
    throw std::runtime_error(who_ + ": " + (dir_ / name).string() + ": write failed" +
                             (err ? std::string(": ") + std::strerror(err) : ""));
}

std::vector<fs::path> StagedDirectory::commit() {
  std::vector<fs::path> out;
  for (const auto& n : names_) {
    std::error_code ec;
    fs::rename(tmp_ / n, dir_ / n, ec);
    if (ec) {
      std::error_code ignore;
      for (const auto& done : out) fs::remove(done, ignore);
      throw std::runtime_error(who_ + ": " + (dir_ / n).string() + ": cannot move into place: " + ec.message());
    }
    out.push_back(dir_ / n);
  }
  committed_ = true;
  return out;
}

}  // namespace cpm::output
