#pragma once
// A small HDF5 writer (libhdf5's C API) for time series: groups, string and number attributes, and
// extendable datasets of rows of doubles that grow by one row per sample. Rows are buffered and
// written in chunks; flush() writes what is buffered and flushes the file. The file is written to
// a temporary sibling and renamed over the target by commit() (as write_file_atomic does), so a
// reader never sees a half-written file; a writer destroyed without commit() removes its temporary.
// Every HDF5 failure throws InputError naming the file.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace bhadyn::io {

class Hdf5Writer {
 public:
  explicit Hdf5Writer(std::filesystem::path path);
  ~Hdf5Writer();
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;

  // Creates a group ("/sensors/MWD"); its parents must exist.
  void create_group(const std::string& path);
  // Creates an extendable dataset of rows of `columns` doubles: shape (rows) for columns == 0,
  // (rows, columns) otherwise. Returns the series handle for append().
  int create_series(const std::string& path, int columns);
  // Appends one row (`columns` values, 1 for a 1D series).
  void append(int series, const double* row);
  void append(int series, double value) { append(series, &value); }
  // Attributes on a group or dataset.
  void attribute(const std::string& object, const std::string& name, const std::string& value);
  void attribute(const std::string& object, const std::string& name, double value);

  void flush();
  // Writes the buffered rows, closes the file and renames it onto the target path.
  void commit();
  const std::filesystem::path& path() const { return path_; }

 private:
  struct Series {
    long long dataset = -1;  // hid_t
    int columns = 0;         // 0: 1D
    std::size_t rows = 0;    // rows in the file
    std::vector<double> buffer;
  };
  void write_buffer(Series& s);
  void close();
  [[noreturn]] void fail(const std::string& what) const;

  std::filesystem::path path_;
  std::filesystem::path temporary_;
  long long file_ = -1;  // hid_t
  std::vector<Series> series_;
  bool committed_ = false;
};

}  // namespace bhadyn::io
