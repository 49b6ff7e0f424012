#include "util/atomic_write.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>

namespace uavplan::util {

void write_file_atomic(const std::filesystem::path& file, std::string_view bytes,
                       std::string_view what) {
  const std::filesystem::path dir =
      file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  // Hidden sibling ".NAME.tmp-XXXXXX" (appended piecewise: GCC 12 warns falsely on "." + s).
  std::string tmp_name(1, '.');
  tmp_name.append(file.filename().string()).append(".tmp-XXXXXX");
  std::string tmpl = (dir / tmp_name).string();
  const auto fail = [&](const std::string& step, int err) {
    std::string msg("cannot write ");
    msg.append(what).append(file.string()).append(": ").append(step);
    throw std::system_error(err, std::generic_category(), msg);
  };
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) fail("cannot create a temporary file in " + dir.string(), errno);
  const auto abandon = [&](const std::string& step) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmpl.c_str());
    fail(step, err);
  };
  // mkstemp creates 0600; an output is an ordinary document: 0644 (less the umask).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(fd, static_cast<mode_t>(0644) & ~mask) != 0) abandon("fchmod of " + tmpl);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      abandon("write to " + tmpl);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) abandon("fsync of " + tmpl);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    fail("close of " + tmpl, err);
  }
  if (::rename(tmpl.c_str(), file.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    fail("rename of " + tmpl, err);
  }
  // Make the rename itself durable; a failure here leaves a complete file, so it is not fatal.
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace uavplan::util
