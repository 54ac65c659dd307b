#include "marionette/formats/file_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace marionette {

Result<std::string> read_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return make_error(path.string() + ": is a directory, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(path.string() + ": cannot open (" + std::strerror(errno) + ")");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return make_error(path.string() + ": read failed");
  return buffer.str();
}

Result<void> write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  const std::string final_name = path.string();
  std::string temp = final_name + ".tmp-XXXXXX";
  // mkstemp keeps the temporary beside the target so rename() stays on one file system
  const int fd = mkstemp(temp.data());
  if (fd < 0) return make_error(final_name + ": cannot write (" + std::strerror(errno) + ")");
  const auto fail = [&](const char* what) -> Result<void> {
    const std::string reason = std::strerror(errno);
    ::close(fd);
    ::unlink(temp.c_str());
    return make_error(final_name + ": " + what + " (" + reason + ")");
  };
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail("write failed");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) return fail("write failed");
  // mkstemp creates 0600; give the file the usual permissions
  ::fchmod(fd, 0644);
  if (::close(fd) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(temp.c_str());
    return make_error(final_name + ": write failed (" + reason + ")");
  }
  if (std::rename(temp.c_str(), final_name.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(temp.c_str());
    return make_error(final_name + ": cannot replace (" + reason + ")");
  }
  return {};
}

}  // namespace marionette
