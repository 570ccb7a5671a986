#include "core/load/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace pddl::core {

namespace {

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string megabytes(std::size_t bytes) { return std::to_string(bytes >> 20) + " MB"; }

}  // namespace

std::optional<std::string> read_input_file(const std::string& path, const std::string& what,
                                           DiagnosticSink& sink) {
  ast::SourceLocation at{path, 0, 0};
  // O_NONBLOCK: opening a FIFO without a writer must not block; fstat on
  // the descriptor (not stat on the name) decides what is read.
  int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) {
    sink.error(at, "cannot open " + what + " file: " + std::strerror(errno));
    return std::nullopt;
  }
  struct stat st {};
  const bool known = fstat(fd, &st) == 0;
  if (!known || !S_ISREG(st.st_mode)) {
    std::string kind = known ? kind_of(st.st_mode) : std::strerror(errno);
    close(fd);
    sink.error(at, "cannot read " + what + " file: it is " + kind + ", not a regular file");
    return std::nullopt;
  }
  if (static_cast<std::size_t>(st.st_size) > kMaxInputBytes) {
    close(fd);
    sink.error(at, what + " file is larger than the input limit of " + megabytes(kMaxInputBytes) + " (" +
                       std::to_string(st.st_size) + " bytes)");
    return std::nullopt;
  }
  std::string text;
  text.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  for (;;) {
    // The file may grow while it is read: read one byte past the cap at most.
    if (got == text.size()) {
      if (text.size() > kMaxInputBytes) break;
      text.resize(std::min(kMaxInputBytes + 1, text.size() * 2 + 4096));
    }
    ssize_t n = read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      int e = errno;
      close(fd);
      sink.error(at, "cannot read " + what + " file: " + std::strerror(e));
      return std::nullopt;
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  close(fd);
  if (got > kMaxInputBytes) {
    sink.error(at, what + " file grew past the input limit of " + megabytes(kMaxInputBytes) +
                       " while it was read");
    return std::nullopt;
  }
  text.resize(got);
  return text;
}

}  // namespace pddl::core
