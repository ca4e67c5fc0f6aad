// A run's output files appear together or not at all: each is written under a hidden temporary
// directory inside the output directory and renamed into place by commit(). A run that fails
// before (a full disk, a figure that could not be drawn, an exception) leaves neither partial
// files nor a mix of two runs' files, and removes the directories it created.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace cpm::output {

class StagedDirectory {
 public:
  /// Creates `dir` (with missing parents) and the temporary directory in it. `who` starts every
  /// error message ("track study"). Throws std::runtime_error naming the directory and why.
  StagedDirectory(std::filesystem::path dir, std::string who);
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;
  /// Removes the temporary directory, and unless committed the directories the constructor made.
  ~StagedDirectory();

  /// The temporary path of output file `name`, for a writer of its own (a program such as
  /// gnuplot, which runs in staging()); commit() moves it.
  std::filesystem::path path(const std::string& name);
  /// Writes output file `name` whole. Throws std::runtime_error naming its final path and why.
  void write(const std::string& name, std::string_view content);
  /// The temporary directory: a working directory for programs that write the files.
  const std::filesystem::path& staging() const { return tmp_; }
  /// Moves every file into place, in the order they were named; returns their final paths.
  /// Throws std::runtime_error when one cannot be moved (those moved before are removed again).
  std::vector<std::filesystem::path> commit();

 private:
  std::filesystem::path dir_, tmp_;
  std::string who_;
  std::vector<std::filesystem::path> created_;
  std::vector<std::string> names_;
  bool committed_ = false;
};

}  // namespace cpm::output
