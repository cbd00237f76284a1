#pragma once
// Writing files without ever damaging an existing one: write a temporary file in the same folder,
// flush and fsync it, then rename it over the target (atomic on POSIX file systems).

#include <filesystem>
#include <string>
#include <string_view>

#include "bhadyn/model/error.hpp"

namespace bhadyn::io {

// An output that could not be written (disk full, no permission, a file where a folder is
// needed). An InputError for the callers that show any file problem to the user (the GUI), but
// the CLI exits with 1 on it, not with the bad-input 2: the input was fine.
class WriteError : public InputError {
 public:
  using InputError::InputError;
};

// Throws WriteError (field empty, file = path) when the folder is not writable or the write fails;
// the existing file is then untouched and the temporary file removed.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// A text file written in pieces (a CSV growing row by row): the rows go to a temporary sibling,
// commit() flushes, fsyncs and renames it onto `path`; destroyed without commit() it removes the
// temporary and leaves any existing file untouched. Failures throw WriteError naming the file.
class AtomicTextFile {
 public:
  explicit AtomicTextFile(std::filesystem::path path);
  ~AtomicTextFile();
  AtomicTextFile(const AtomicTextFile&) = delete;
  AtomicTextFile& operator=(const AtomicTextFile&) = delete;
  void write(std::string_view text);
  void flush();
  void commit();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::string temporary_;
  int fd_ = -1;
  std::string buffer_;
};

// Reads a whole file; throws InputError naming the file when it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace bhadyn::io
