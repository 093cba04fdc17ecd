#pragma once
/// \file All-or-nothing output files: each file is written under a temporary name in its own directory and renamed
/// into place only when every file of the set is complete and its stream reported no error, so that a failed run
/// leaves the previous outputs untouched (POSIX: mkstemp, rename).
#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace lvtraj::io {

/// Thrown when an output cannot be written; what() names the file and the cause.
class output_error : public std::runtime_error {
 public:
  output_error(const std::filesystem::path& file, const std::string& cause)
      : std::runtime_error("cannot write " + file.string() + ": " + cause), file_(file) {}
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }

 private:
  std::filesystem::path file_;
};

namespace detail {
/// A new empty file `<dir>/.<name>.XXXXXX` with the permissions a plain open would give it (0666 minus the umask).
/// \param blame the path an error names (`final`, or the directory being checked)
inline std::filesystem::path make_temporary(const std::filesystem::path& final, const std::filesystem::path& blame) {
  const std::filesystem::path dir = final.has_parent_path() ? final.parent_path() : std::filesystem::path(".");
  std::string templ = (dir / ("." + final.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(templ.data());
  if (fd < 0) throw output_error(blame, std::strerror(errno));
  const mode_t mask = ::umask(0);
  ::umask(mask);
  const int rc = ::fchmod(fd, 0666 & ~mask);
  const int err = errno;
  ::close(fd);
  if (rc != 0) {
    std::remove(templ.c_str());
    throw output_error(blame, std::strerror(err));
  }
  return templ;
}
}  // namespace detail

/// Checks, before any work, that `dir` exists or can be created and that a file can be created in it.
/// \param dir the output directory (created with its parents if missing)
/// \throws output_error naming `dir` and the cause
inline void require_writable_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw output_error(dir, ec.message());
  if (!std::filesystem::is_directory(dir, ec)) throw output_error(dir, "not a directory");
  std::remove(detail::make_temporary(dir / "write-test", dir).c_str());
}

/// Checks, before any work, that the file `path` can be written: its directory accepts new files, or `path` is an
/// existing non-regular file (a device or a pipe, written in place) that can be opened for writing.
/// \throws output_error naming `path` and the cause
inline void require_writable_file(const std::filesystem::path& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    if (std::filesystem::is_directory(st)) throw output_error(path, "is a directory");
    if (::access(path.c_str(), W_OK) != 0) throw output_error(path, std::strerror(errno));
    return;
  }
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(dir, ec)) throw output_error(path, "no directory " + dir.string());
  std::remove(detail::make_temporary(path, path).c_str());
}

/// A set of output files that appear together or not at all.
///
///     io::staged_outputs out;
///     out.write(dir / "a.csv", [&](std::ostream& os) { write_trajectory_csv(os, samples); });
///     const auto png = out.stage(dir / "a.png");   // for a file another program writes
///     out.commit();                                 // every file appears under its final name
///
/// A regular (or new) file is written to a temporary name beside it and renamed in commit(); an existing
/// non-regular file (/dev/stdout, a pipe) cannot be renamed over and is written in place, its stream checked.
/// Uncommitted temporaries are removed by the destructor: an exception anywhere leaves the old files as they were.
class staged_outputs {
 public:
  staged_outputs() = default;
  staged_outputs(const staged_outputs&) = delete;
  staged_outputs& operator=(const staged_outputs&) = delete;
  ~staged_outputs() {
    for (const auto& f : files_)
      if (f.temporary != f.final) std::remove(f.temporary.c_str());
  }

  /// Reserves `final` and returns the path to write it to (a new empty temporary, or `final` itself if it is an
  /// existing non-regular file).
  /// \throws output_error if no temporary can be created beside `final`
  std::filesystem::path stage(const std::filesystem::path& final) {
    std::error_code ec;
    std::filesystem::path target = final;
    if (std::filesystem::is_symlink(final, ec)) {  // replace the file the link points at, keep the link
      const auto resolved = std::filesystem::canonical(final, ec);
      if (!ec) target = resolved;
    }
    const auto st = std::filesystem::status(target, ec);
    const bool in_place = std::filesystem::exists(st) && !std::filesystem::is_regular_file(st);
    files_.push_back({target, in_place ? target : detail::make_temporary(target, final)});
    return files_.back().temporary;
  }

  /// Writes `final` through `write(std::ostream&)` and checks that every byte reached the file.
  /// \returns the path the data is at until commit() (to be read by another program, e.g. a plot)
  /// \throws output_error naming `final` if the stream reported an error
  template <class Writer>
  std::filesystem::path write(const std::filesystem::path& final, Writer&& write) {
    const auto path = stage(final);
    std::ofstream os(path, std::ios::binary | std::ios::trunc);
    if (!os) throw output_error(final, std::strerror(errno));
    std::forward<Writer>(write)(static_cast<std::ostream&>(os));
    os.flush();
    if (!os) throw output_error(final, std::string("write failed: ") + std::strerror(errno));
    os.close();
    if (os.fail()) throw output_error(final, std::string("close failed: ") + std::strerror(errno));
    return path;
  }

  /// Renames every staged file into place.
  /// \throws output_error naming the first file that could not be renamed
  void commit() {
    for (auto& f : files_) {
      if (f.temporary == f.final) continue;
      if (std::rename(f.temporary.c_str(), f.final.c_str()) != 0) throw output_error(f.final, std::strerror(errno));
      f.temporary = f.final;
    }
    files_.clear();
  }

 private:
  struct file {
    std::filesystem::path final, temporary;
  };
  std::vector<file> files_;
};

}  // namespace lvtraj::io
