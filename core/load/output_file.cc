#include "core/load/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <streambuf>
#include <system_error>

#include "core/load/run_limits.h"

namespace pddl::core {

namespace {

namespace fs = std::filesystem;

// An ostream buffer over a file descriptor that remembers the first failed
// write (std::ofstream hides errno, and its close is not checked by anyone).
class FdBuffer : public std::streambuf {
 public:
  explicit FdBuffer(int fd) : fd_(fd) { setp(buffer_, buffer_ + sizeof buffer_); }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (sync() != 0) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }

  int sync() override {
    const char* p = pbase();
    while (error_ == 0 && p < pptr()) {
      ssize_t n = write(fd_, p, static_cast<std::size_t>(pptr() - p));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        error_ = n < 0 ? errno : EIO;
        break;
      }
      p += n;
    }
    setp(buffer_, buffer_ + sizeof buffer_);
    return error_ == 0 ? 0 : -1;
  }

 private:
  int fd_;
  int error_ = 0;
  char buffer_[1 << 16];
};

// 'text' (built by append: GCC 12 warns falsely, -Wrestrict, on "'" + s).
std::string quoted(const std::string& text) {
  std::string q("'");
  q.append(text).append("'");
  return q;
}

std::string cannot_write(const std::string& path, const std::string& why) {
  return "cannot write " + quoted(path) + ": " + why;
}

// Fills the stream over `fd`, then closes it; the first error's errno or 0.
int fill_and_close(int fd, const std::function<void(std::ostream&)>& fill) {
  FdBuffer buffer(fd);
  std::ostream out(&buffer);
  fill(out);
  out.flush();
  int error = buffer.error();
  if (error == 0 && !out) error = EIO;
  if (close(fd) != 0 && error == 0) error = errno;
  return error;
}

// The process's umask, read without changing it (umask(2) would, for a
// moment, for every thread).
mode_t current_umask() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "Umask:") {
      std::string value;
      status >> value;
      return static_cast<mode_t>(std::strtol(value.c_str(), nullptr, 8));
    }
  }
  return 022;
}

std::string write_in_place(const std::string& path, const std::function<void(std::ostream&)>& fill) {
  int fd = open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return cannot_write(path, std::strerror(errno));
  int error = fill_and_close(fd, fill);
  return error == 0 ? "" : cannot_write(path, std::strerror(error));
}

std::string missing_folder(const std::string& path, const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return cannot_write(path, "the folder " + quoted(dir.string()) + " does not exist");
  if (!fs::is_directory(dir, ec)) return cannot_write(path, quoted(dir.string()) + " is not a folder");
  return "";
}

}  // namespace

std::string write_output_file(const std::string& path,
                              const std::function<void(std::ostream&)>& fill) {
  if (path.empty()) return cannot_write(path, "empty file name");
  struct stat st {};
  const bool exists = stat(path.c_str(), &st) == 0;  // follows links
  if (exists && S_ISDIR(st.st_mode)) return cannot_write(path, "it is a directory");
  if (exists && !S_ISREG(st.st_mode)) return write_in_place(path, fill);
  if (exists && access(path.c_str(), W_OK) != 0) return cannot_write(path, std::strerror(errno));
  std::error_code ec;
  fs::path target = exists ? fs::canonical(path, ec) : fs::path(path);
  if (ec) target = path;
  fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (std::string why = missing_folder(path, dir); !why.empty()) return why;
  // Built by append: GCC 12 warns falsely (-Wrestrict) on "." + string.
  std::string hidden(".");
  hidden.append(target.filename().string()).append(".tmp-XXXXXX");
  std::string temp = (dir / hidden).string();
  int fd = mkostemp(temp.data(), O_CLOEXEC);
  if (fd < 0) return cannot_write(path, std::strerror(errno));
  note_temporary_file(temp);
  // The new file gets the old one's mode, or what open(2) would have given.
  mode_t mode = exists ? (st.st_mode & 07777) : (0666 & ~current_umask());
  if (fchmod(fd, mode) != 0) {
    // Keeps mkstemp's 0600: stricter, never looser.
  }
  int error = fill_and_close(fd, fill);
  if (error == 0 && rename(temp.c_str(), target.c_str()) != 0) error = errno;
  if (error != 0) unlink(temp.c_str());
  forget_temporary_file();
  return error == 0 ? "" : cannot_write(path, std::strerror(error));
}

std::string copy_to_output_file(const std::string& source, const std::string& path) {
  std::ifstream in(source, std::ios::binary);
  if (!in) return "cannot read " + quoted(source);
  bool read_ok = true;
  std::string why = write_output_file(path, [&](std::ostream& out) {
    out << in.rdbuf();
    read_ok = !in.bad();
  });
  if (why.empty() && !read_ok) return "cannot read " + quoted(source);
  return why;
}

TemporaryFile::TemporaryFile(const std::string& name, const std::string& suffix) {
  std::error_code ec;
  fs::path dir = fs::temp_directory_path(ec);
  if (ec) dir = "/tmp";
  std::string temp = (dir / ("pddl-" + name + "-XXXXXX" + suffix)).string();
  int fd = mkostemps(temp.data(), static_cast<int>(suffix.size()), O_CLOEXEC);
  if (fd < 0) return;
  close(fd);
  path_ = temp;
}

TemporaryFile::~TemporaryFile() {
  if (!path_.empty()) unlink(path_.c_str());
}

namespace {

struct FileIdentity {
  bool exists = false;
  bool regular = false;
  dev_t device = 0;
  ino_t inode = 0;
  std::string canonical;  // for files that do not exist yet
};

FileIdentity identify(const std::string& path) {
  FileIdentity id;
  struct stat st {};
  if (stat(path.c_str(), &st) == 0) {
    id.exists = true;
    id.regular = S_ISREG(st.st_mode);
    id.device = st.st_dev;
    id.inode = st.st_ino;
  }
  std::error_code ec;
  fs::path c = fs::weakly_canonical(fs::absolute(path, ec), ec);
  id.canonical = ec ? fs::absolute(path).lexically_normal().string() : c.string();
  return id;
}

bool same_file(const FileIdentity& a, const FileIdentity& b) {
  if (a.exists && b.exists) return a.device == b.device && a.inode == b.inode;
  return a.canonical == b.canonical;
}

}  // namespace

std::string check_output_paths(const std::vector<NamedPath>& inputs,
                               const std::vector<NamedPath>& outputs) {
  std::vector<std::pair<const NamedPath*, FileIdentity>> seen;
  for (const NamedPath& out : outputs) {
    if (out.path.empty()) continue;
    FileIdentity id = identify(out.path);
    for (const NamedPath& in : inputs) {
      if (!in.path.empty() && same_file(id, identify(in.path))) {
        return out.option + " " + quoted(out.path) + " is the " + in.option +
               " file; refusing to overwrite an input";
      }
    }
    // Two outputs on one device (/dev/null) lose nothing.
    for (const auto& [other, other_id] : seen) {
      if ((!id.exists || id.regular) && same_file(id, other_id)) {
        return other->option + " and " + out.option + " name the same file " + quoted(out.path) +
               "; one would overwrite the other";
      }
    }
    seen.emplace_back(&out, id);
  }
  return "";
}

}  // namespace pddl::core
