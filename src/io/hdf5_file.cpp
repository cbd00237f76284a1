#include "bhadyn/io/hdf5_file.hpp"

#include <hdf5.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <system_error>

#include "bhadyn/model/error.hpp"

namespace bhadyn::io {

namespace {

constexpr std::size_t kChunkRows = 256;  // rows buffered and written per HDF5 chunk

std::filesystem::path temporary_for(const std::filesystem::path& path) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  return dir / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()));
}

// Opens a group or dataset by path (H5Oopen), closed at scope end.
struct ObjectHandle {
  hid_t id;
  ~ObjectHandle() {
    if (id >= 0) H5Oclose(id);
  }
};

}  // namespace

Hdf5Writer::Hdf5Writer(std::filesystem::path path)
    : path_(std::move(path)), temporary_(temporary_for(path_)) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by the return codes
  file_ = H5Fcreate(temporary_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) fail("cannot create the HDF5 file (is the folder writable?)");
}

Hdf5Writer::~Hdf5Writer() {
  if (!committed_) {
    close();
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
  }
}

void Hdf5Writer::fail(const std::string& what) const {
  throw InputError("", "HDF5: " + what, path_.string());
}

void Hdf5Writer::create_group(const std::string& path) {
  const hid_t g = H5Gcreate2(file_, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) fail("cannot create the group " + path);
  H5Gclose(g);
}

int Hdf5Writer::create_series(const std::string& path, int columns) {
  const int rank = columns > 0 ? 2 : 1;
  const std::array<hsize_t, 2> start{0, static_cast<hsize_t>(columns)};
  const std::array<hsize_t, 2> unlimited{H5S_UNLIMITED, static_cast<hsize_t>(columns)};
  const std::array<hsize_t, 2> chunk{kChunkRows, static_cast<hsize_t>(columns)};
  const hid_t space = H5Screate_simple(rank, start.data(), unlimited.data());
  const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(props, rank, chunk.data());
  const hid_t ds =
      H5Dcreate2(file_, path.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, props, H5P_DEFAULT);
  H5Pclose(props);
  H5Sclose(space);
  if (ds < 0) fail("cannot create the dataset " + path);
  Series s;
  s.dataset = ds;
  s.columns = columns;
  s.buffer.reserve(kChunkRows * static_cast<std::size_t>(std::max(columns, 1)));
  series_.push_back(std::move(s));
  return static_cast<int>(series_.size()) - 1;
}

void Hdf5Writer::append(int series, const double* row) {
  Series& s = series_.at(static_cast<std::size_t>(series));
  const std::size_t width = static_cast<std::size_t>(std::max(s.columns, 1));
  s.buffer.insert(s.buffer.end(), row, row + width);
  if (s.buffer.size() >= kChunkRows * width) write_buffer(s);
}

void Hdf5Writer::write_buffer(Series& s) {
  const std::size_t width = static_cast<std::size_t>(std::max(s.columns, 1));
  const std::size_t rows = s.buffer.size() / width;
  if (rows == 0) return;
  const int rank = s.columns > 0 ? 2 : 1;
  const std::array<hsize_t, 2> extent{s.rows + rows, static_cast<hsize_t>(s.columns)};
  if (H5Dset_extent(s.dataset, extent.data()) < 0) fail("cannot extend a dataset");
  const hid_t file_space = H5Dget_space(s.dataset);
  const std::array<hsize_t, 2> offset{s.rows, 0};
  const std::array<hsize_t, 2> count{rows, static_cast<hsize_t>(s.columns)};
  H5Sselect_hyperslab(file_space, H5S_SELECT_SET, offset.data(), nullptr, count.data(), nullptr);
  const hid_t memory_space = H5Screate_simple(rank, count.data(), nullptr);
  const herr_t status = H5Dwrite(s.dataset, H5T_NATIVE_DOUBLE, memory_space, file_space,
                                 H5P_DEFAULT, s.buffer.data());
  H5Sclose(memory_space);
  H5Sclose(file_space);
  if (status < 0) fail("cannot write a dataset (disk full?)");
  s.rows += rows;
  s.buffer.clear();
}

void Hdf5Writer::attribute(const std::string& object, const std::string& name,
                           const std::string& value) {
  const ObjectHandle o{H5Oopen(file_, object.c_str(), H5P_DEFAULT)};
  if (o.id < 0) fail("no object " + object + " for the attribute " + name);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, std::max<std::size_t>(value.size(), 1));
  H5Tset_strpad(type, H5T_STR_NULLTERM);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(o.id, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = attr < 0 ? -1 : H5Awrite(attr, type, value.c_str());
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  if (status < 0) fail("cannot write the attribute " + name + " of " + object);
}

void Hdf5Writer::attribute(const std::string& object, const std::string& name, double value) {
  const ObjectHandle o{H5Oopen(file_, object.c_str(), H5P_DEFAULT)};
  if (o.id < 0) fail("no object " + object + " for the attribute " + name);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr =
      H5Acreate2(o.id, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = attr < 0 ? -1 : H5Awrite(attr, H5T_NATIVE_DOUBLE, &value);
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  if (status < 0) fail("cannot write the attribute " + name + " of " + object);
}

void Hdf5Writer::flush() {
  for (Series& s : series_)
    write_buffer(s);
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) fail("cannot flush the file");
}

void Hdf5Writer::close() {
  for (Series& s : series_) {
    if (s.dataset >= 0) H5Dclose(s.dataset);
    s.dataset = -1;
  }
  if (file_ >= 0) H5Fclose(file_);
  file_ = -1;
}

void Hdf5Writer::commit() {
  flush();
  close();
  std::error_code ec;
  std::filesystem::rename(temporary_, path_, ec);
  if (ec) fail("cannot rename the finished file into place: " + ec.message());
  committed_ = true;
}

}  // namespace bhadyn::io
