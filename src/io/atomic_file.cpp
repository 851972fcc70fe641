// SPDX-License-Identifier: MIT
#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpsfsi {

namespace {

[[noreturn]] void throw_errno(const std::string& what, const std::filesystem::path& p) {
  const int err = errno;
  throw std::runtime_error(what + " '" + p.string() + "': " + std::strerror(err));
}

/// fsync the file or directory at `p` (opened read-only, which Linux allows for fsync).
void fsync_path(const std::filesystem::path& p, bool directory) {
  const int flags = O_RDONLY | O_CLOEXEC | (directory ? O_DIRECTORY : 0);
  const int fd = ::open(p.c_str(), flags);
  if (fd < 0) throw_errno("cannot open for fsync", p);
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    errno = err;
    throw_errno("fsync failed for", p);
  }
  ::close(fd);
}

/// Write all of `data` to `fd`, retrying on short writes and EINTR.
void write_all(int fd, std::string_view data, const std::filesystem::path& p) {
  const char* ptr = data.data();
  std::size_t left = data.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, ptr, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw_errno("write failed for", p);
    }
    ptr += n;
    left -= static_cast<std::size_t>(n);
  }
}

/// Create an empty, uniquely named temporary next to `target`; returns its path and open fd.
std::pair<std::filesystem::path, int> make_temp_beside(const std::filesystem::path& target) {
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(dir))
    throw std::runtime_error("cannot write '" + target.string() + "': directory '" + dir.string() +
                             "' does not exist");
  // (Built piecewise: `"." + string` trips a GCC 12 -Wrestrict false positive.)
  std::string leaf(".");
  leaf += target.filename().string();
  leaf += ".tmpXXXXXX";
  const std::string pattern = (dir / leaf).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) throw_errno("cannot create temporary file for", target);
  // mkstemp creates the file with mode 0600; output files should be readable like any other.
  ::fchmod(fd, 0644);
  return {std::filesystem::path(name.data()), fd};
}

/// Move a complete, fsynced temporary over the target and make the rename durable.
void commit(const std::filesystem::path& temp, const std::filesystem::path& target) {
  if (::rename(temp.c_str(), target.c_str()) != 0) throw_errno("cannot rename temporary file onto", target);
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  fsync_path(dir, true);
}

void remove_quietly(const std::filesystem::path& p) {
  std::error_code ec;
  std::filesystem::remove(p, ec);
}

}  // namespace

void write_file_atomically(const std::filesystem::path& target,
                           const std::function<void(const std::filesystem::path& temp_path)>& writer) {
  auto [temp, fd] = make_temp_beside(target);
  ::close(fd);  // the writer opens the file by name
  try {
    writer(temp);
    if (!std::filesystem::is_regular_file(temp))
      throw std::runtime_error("writer for '" + target.string() + "' removed or replaced its temporary file");
    fsync_path(temp, false);
    commit(temp, target);
  } catch (...) {
    remove_quietly(temp);
    throw;
  }
}

void write_file_atomically(const std::filesystem::path& target, std::string_view contents) {
  auto [temp, fd] = make_temp_beside(target);
  try {
    write_all(fd, contents, temp);
    if (::fsync(fd) != 0) throw_errno("fsync failed for", temp);
    if (::close(fd) != 0) {
      fd = -1;
      throw_errno("close failed for", temp);
    }
    fd = -1;
    commit(temp, target);
  } catch (...) {
    if (fd >= 0) ::close(fd);
    remove_quietly(temp);
    throw;
  }
}

}  // namespace mpsfsi
