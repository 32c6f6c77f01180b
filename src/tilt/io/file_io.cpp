// Checked file reading and writing (file_io.hpp), on POSIX calls so that opening never
// blocks (O_NONBLOCK: a FIFO without a writer opens at once and is then refused) and every
// failure keeps its errno for the message.
#include "tilt/io/file_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "tilt/core/input_error.hpp"

namespace tilt::io {
namespace {

// The system's reason in the words of the other messages (lower case, short).
std::string reason(int err) {
  switch (err) {
    case ENOENT: return "no such file";
    case ELOOP: return "too many levels of symbolic links (a symlink loop?)";
    case EACCES: return "permission denied";
    case ENOTDIR: return "a part of the path is not a directory";
    case ENAMETOOLONG: return "file name too long";
    case ENOSPC: return "no space left on device";
    default: break;
  }
  std::string s = std::strerror(err);
  if (!s.empty() && s[0] >= 'A' && s[0] <= 'Z') s[0] = static_cast<char>(s[0] - 'A' + 'a');
  return s;
}

std::string kind_of(mode_t m) {
  if (S_ISFIFO(m)) return "a named pipe (FIFO)";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

std::string too_large(std::uint64_t max_bytes) { return "file too large (limit " + std::to_string(max_bytes) + " bytes)"; }

}  // namespace

std::string read_input(const std::string& path, std::uint64_t max_bytes) {
  if (path.empty()) throw InputError("the file name is empty");
  // `-` is standard input for every reader (SPEC.md: worlds and plans may come from stdin).
  const Fd f{::open(path == "-" ? "/dev/stdin" : path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (f.fd < 0) throw InputError(path, 0, 0, "cannot open: " + reason(errno));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) throw InputError(path, 0, 0, "cannot read: " + reason(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(path, 0, 0, "cannot read: is a directory");
  if (!S_ISREG(st.st_mode)) {
    // A pipe or terminal is read only when it is this process's standard input (e.g.
    // /dev/stdin): then blocking until the writer is done is what the user asked for.
    struct stat in {};
    if (::fstat(0, &in) != 0 || in.st_dev != st.st_dev || in.st_ino != st.st_ino)
      throw InputError(path, 0, 0, "cannot read: " + kind_of(st.st_mode) + ", not a regular file or standard input");
    ::fcntl(f.fd, F_SETFL, ::fcntl(f.fd, F_GETFL) & ~O_NONBLOCK);
  } else if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    throw InputError(path, 0, 0, too_large(max_bytes));
  }
  std::string bytes;
  // Regular files: the size is known (one read past it sees the end). Streams grow by
  // doubling, but never past the cap, so an endless input costs at most the cap.
  std::size_t capacity = S_ISREG(st.st_mode) ? static_cast<std::size_t>(st.st_size) + 1 : std::size_t{1} << 16;
  std::size_t used = 0;
  while (true) {
    if (used == capacity) capacity = static_cast<std::size_t>(std::min<std::uint64_t>(2 * capacity, max_bytes + 1));
    bytes.resize(capacity);
    const ssize_t n = ::read(f.fd, bytes.data() + used, capacity - used);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path, 0, 0, "read error: " + reason(errno));
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
    if (used > max_bytes) throw InputError(path, 0, 0, too_large(max_bytes));
  }
  bytes.resize(used);
  return bytes;
}

void write_output(const std::string& path, std::string_view bytes) {
  if (path.empty()) throw InputError("the output file name is empty");
  Fd f{::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666)};
  if (f.fd < 0) throw InputError(path, 0, 0, "cannot open for writing: " + reason(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(f.fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw InputError(path, 0, 0, "write failed: " + reason(n < 0 ? errno : EIO));
    done += static_cast<std::size_t>(n);
  }
  // close() reports delayed write errors (e.g. on network file systems).
  const int fd = f.fd;
  f.fd = -1;
  if (::close(fd) != 0) throw InputError(path, 0, 0, "write failed: " + reason(errno));
}

void finish_stdout() {
  errno = 0;
  std::cout.flush();
  const bool lost = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  // errno is the flush's reason; a write that failed earlier (line-buffered) left none.
  if (lost) throw InputError("<stdout>", 0, 0, "write failed" + (errno != 0 ? ": " + reason(errno) : std::string()));
}

}  // namespace tilt::io
