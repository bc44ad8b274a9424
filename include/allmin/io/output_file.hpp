// Output files that appear only complete, with every write checked: the one way allmin writes
// a file (results folders, `allmin mtu/export/validate/view`).
//   OutputFile  writes to a temporary file beside the target, ".NAME.tmp-PID" in the same
//               folder, and commit() flushes, closes and renames it over NAME (rename is atomic
//               within a folder): a reader sees the old file or the whole new one, never a
//               part. Destroyed without commit() (an error, an exception), it removes the
//               temporary file. A process killed by SIGKILL leaves the temporary file behind
//               (a hidden name, never the target's). There is no fsync: atomic against a
//               crashed or killed process, not against a power failure.
//               A target that exists and is not a regular file (a device such as /dev/null or
//               /dev/full, a pipe) is written in place: renaming over it would replace it. A
//               symbolic link is followed (the file it names is replaced, not the link).
//   write_file  a whole text so.
// Every failure (create, write, close, rename) throws OutputError, an InputError read as
// "PATH: error: cannot write: REASON" with the system's reason (e.g. "No space left on
// device"), PATH the target as given (file()), "cannot write: REASON" its message().
#pragma once

#include <string>
#include <string_view>

#include "allmin/io/input_error.hpp"

namespace allmin {

class OutputError : public InputError {
 public:
  OutputError(std::string file, std::string message)
      : InputError(std::move(file), {}, "", std::move(message)) {}
};

class OutputFile {
 public:
  // Opens the temporary file (or the special file in place); throws OutputError.
  explicit OutputFile(std::string path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Appends to a fixed buffer, written out when full: no allocation per call once open (text
  // longer than the buffer is written straight through). Throws OutputError.
  void write(std::string_view text);
  // Flushes, closes and renames over the target; throws OutputError (the temporary file is
  // then removed). Once only.
  void commit();
  // Closes and removes the temporary file without touching the target (no-op after commit).
  void discard() noexcept;

  const std::string& path() const { return path_; }

 private:
  void flush();
  [[noreturn]] void fail(const char* what, int error);

  std::string path_;  // the target, as given (for messages)
  std::string target_, temporary_;
  int fd_ = -1;
  bool in_place_ = false, committed_ = false;
  std::string buffer_;
};

// `text` as the whole content of `path`, through an OutputFile.
void write_file(const std::string& path, std::string_view text);

}  // namespace allmin
