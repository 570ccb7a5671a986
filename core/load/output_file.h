// The files a user asks the tools to write (plans, JSON, traces, plots),
// written so that none is ever left half written and no failure passes for
// success.
//
// A regular target (or one that does not exist yet) is written to a
// temporary file in the same folder, which is closed and checked, then
// renamed over the target: a crash, a full disk or a limit leaves the old
// file (or none), never part of a new one. A target that exists and is not
// a regular file (/dev/null, /dev/full, a FIFO, /dev/stdout) is written in
// place, since renaming over it would replace the device; its writes and
// close are checked all the same. A symbolic link is followed (the file it
// names is replaced, the link stays).
//
// check_output_paths() is the usage check made before anything runs: an
// output that is one of the inputs, or two outputs on one file, would lose
// data (the domain replaced by the plan).
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace pddl::core {

// Writes what `fill` puts into the stream to `path`. Returns "" on success,
// else the reason, e.g. "cannot write 'out/p.plan': No such file or
// directory". Nothing is left at `path` or beside it on failure.
std::string write_output_file(const std::string& path,
                              const std::function<void(std::ostream&)>& fill);

// Copies the file at `source` to `path` the same way (the PNG made by an
// external converter into a private temporary file).
std::string copy_to_output_file(const std::string& source, const std::string& path);

// A private temporary file (mkstemp in the system's temporary folder, name
// pddl-NAME-XXXXXX.SUFFIX), deleted when the object dies. path() is empty
// if it could not be made.
class TemporaryFile {
 public:
  TemporaryFile(const std::string& name, const std::string& suffix);
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// One path named by an option (or an argument) of the command line.
struct NamedPath {
  std::string option;  // "--plan-out", "domain", ...
  std::string path;    // empty = not given
};

// "" when fine, else the usage error: an output that is the same file as an
// input (same device and inode, or the same canonical path when the output
// does not exist yet), or two outputs on the same regular file.
std::string check_output_paths(const std::vector<NamedPath>& inputs,
                               const std::vector<NamedPath>& outputs);

}  // namespace pddl::core
