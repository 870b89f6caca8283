#include "io/hdf5_output.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>

#include "core/error.hpp"
#include "io/checksum.hpp"

namespace cloglb::io {

namespace {

// Owns one HDF5 identifier and closes it with the matching call.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
    if (id_ < 0) throw IoError("HDF5: " + what + " failed");
  }
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void check(herr_t status, const std::string& what) {
  if (status < 0) throw IoError("HDF5: " + what + " failed");
}

// HDF5 prints its error stack on stderr by default; cloglb reports failures itself, naming the
// file and the reason, so the stack is silenced while a file is written or read.
class QuietErrors {
 public:
  QuietErrors() {
    // HDF5 1.10 keeps a file whose close failed (a full disk) half open, and its exit handler
    // then crashes closing it: the library is told to install none (the call must precede all
    // others; every file cloglb opens is closed by cloglb)
    static const bool no_exit_handler = (H5dont_atexit(), true);
    (void)no_exit_handler;
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

template <class T>
hid_t native();
template <>
hid_t native<double>() {
  return H5T_NATIVE_DOUBLE;
}
template <>
hid_t native<float>() {
  return H5T_NATIVE_FLOAT;
}
template <>
hid_t native<std::int64_t>() {
  return H5T_NATIVE_INT64;
}
template <>
hid_t native<std::uint64_t>() {
  return H5T_NATIVE_UINT64;
}
template <>
hid_t native<int>() {
  return H5T_NATIVE_INT;
}

template <class T>
void write_dataset(hid_t where, const std::string& name, const T* data, hsize_t n) {
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, "dataspace " + name);
  Handle set(
      H5Dcreate2(where, name.c_str(), native<T>(), space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose, "create " + name);
  if (n > 0)
    check(H5Dwrite(set, native<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + name);
}

template <class T>
std::vector<T> read_dataset(hid_t where, const std::string& name) {
  Handle set(H5Dopen2(where, name.c_str(), H5P_DEFAULT), H5Dclose, "open dataset " + name);
  Handle space(H5Dget_space(set), H5Sclose, "dataspace of " + name);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  // a damaged header can claim any length: never allocate more than the file stores
  if (n < 0 || (n > 0 && hsize_t(n) * sizeof(T) > H5Dget_storage_size(set)))
    throw IoError("dataset " + name + " claims more elements than the file stores");
  std::vector<T> out(static_cast<std::size_t>(n));
  if (n > 0)
    check(H5Dread(set, native<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "read " + name);
  return out;
}

template <class T>
void write_attribute(hid_t where, const std::string& name, const T* values, hsize_t n) {
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, "attribute space");
  Handle a(H5Acreate2(where, name.c_str(), native<T>(), space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
           "attribute " + name);
  check(H5Awrite(a, native<T>(), values), "write attribute " + name);
}

void write_attribute(hid_t where, const std::string& name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
  check(H5Tset_size(type, value.size() > 0 ? value.size() : 1), "string size");
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
  Handle a(H5Acreate2(where, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
           "attribute " + name);
  check(H5Awrite(a, type, value.c_str()), "write attribute " + name);
}

template <class T>
std::vector<T> read_attribute(hid_t where, const std::string& name) {
  Handle a(H5Aopen(where, name.c_str(), H5P_DEFAULT), H5Aclose, "open attribute " + name);
  Handle space(H5Aget_space(a), H5Sclose, "attribute space");
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0 || n > 64) throw IoError("attribute " + name + " has " + std::to_string(n) + " values");
  std::vector<T> out(static_cast<std::size_t>(n));
  check(H5Aread(a, native<T>(), out.data()), "read attribute " + name);
  return out;
}

std::string read_string_attribute(hid_t where, const std::string& name) {
  Handle a(H5Aopen(where, name.c_str(), H5P_DEFAULT), H5Aclose, "open attribute " + name);
  Handle type(H5Aget_type(a), H5Tclose, "attribute type");
  const std::size_t size = H5Tget_size(type);
  if (size == 0 || size > 4096) throw IoError("attribute " + name + " has a damaged size");
  std::string s(size, '\0');
  check(H5Aread(a, type, s.data()), "read attribute " + name);
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

void write_series(hid_t file, const TimeSeries& series, const std::string& name = "diagnostics") {
  Handle group(H5Gcreate2(file, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
               "group " + name);
  std::vector<double> column(series.rows.size());
  for (std::size_t c = 0; c < series.columns.size(); ++c) {
    for (std::size_t r = 0; r < series.rows.size(); ++r) column[r] = series.rows[r][c];
    write_dataset(group, series.columns[c], column.data(), column.size());
    Handle set(H5Dopen2(group, series.columns[c].c_str(), H5P_DEFAULT), H5Dclose,
               "reopen " + series.columns[c]);
    write_attribute(set, "units", c < series.units.size() ? series.units[c] : std::string("1"));
    const int index = int(c);
    write_attribute(set, "column", &index, 1);
  }
}

TimeSeries read_series(hid_t file) {
  TimeSeries s;
  Handle group(H5Gopen2(file, "diagnostics", H5P_DEFAULT), H5Gclose, "group diagnostics");
  H5G_info_t info;
  check(H5Gget_info(group, &info), "group info");
  std::vector<std::vector<double>> columns(info.nlinks);
  s.columns.resize(info.nlinks);
  s.units.resize(info.nlinks);
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    char name[256];
    if (H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name,
                           H5P_DEFAULT) < 0)
      throw IoError("HDF5: name of diagnostics column " + std::to_string(i) + " unreadable");
    Handle set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose, std::string("open ") + name);
    const int c = read_attribute<int>(set, "column").at(0);
    s.columns.at(c) = name;
    s.units.at(c) = read_string_attribute(set, "units");
    columns.at(c) = read_dataset<double>(group, name);
  }
  const std::size_t rows = columns.empty() ? 0 : columns[0].size();
  for (std::size_t r = 0; r < rows; ++r) {
    std::vector<double> row;
    for (const auto& col : columns) row.push_back(col.at(r));
    s.rows.push_back(row);
  }
  return s;
}

void write_attributes(hid_t file, const RunAttributes& a) {
  write_attribute(file, "case", a.case_name);
  write_attribute(file, "dx_m", &a.dx_m, 1);
  write_attribute(file, "dt_s", &a.dt_s, 1);
}

// Creates a temporary, lets `fill` write into it, closes it (checking the close, where HDF5
// flushes), renames it onto `path`. Any failure removes the temporary and names `path` with the
// system's reason.
template <class Fill>
void write_file(const std::string& path, Fill&& fill) {
  const QuietErrors quiet;
  const std::string tmp = temporary_path(path);
  // the 1.8 file format and later: every metadata block (superblock, object headers, B-trees,
  // heaps) carries its own checksum, so a damaged header is refused by HDF5 itself
  Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "file access list");
  check(H5Pset_libver_bounds(access, H5F_LIBVER_V18, H5F_LIBVER_LATEST), "format bounds");
  errno = 0;
  const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
  if (file < 0) fail_write(path, tmp, "HDF5: creating its temporary", errno);
  try {
    fill(file);
  } catch (const IoError& e) {
    const int err = errno;
    H5Fclose(file);
    fail_write(path, tmp, e.what(), err);
  }
  if (H5Fclose(file) < 0) fail_write(path, tmp, "HDF5: closing (flushing) the file", errno);
  commit_temporary(tmp, path);
}

const char* kCheckpointFormat = "cloglb checkpoint 2";

// Every stored value of a checkpoint, the metadata included, so that no flipped bit passes.
std::uint64_t checksum_of(const CheckpointData& c) {
  Checksum sum;
  sum.add("case", c.attrs.case_name);
  sum.add("dx_m", &c.attrs.dx_m, 1);
  sum.add("dt_s", &c.attrs.dt_s, 1);
  sum.add("step", &c.step, 1);
  sum.add("cells", c.cells.data(), 3);
  const std::int64_t single = c.single_precision ? 1 : 0;
  sum.add("precision", &single, 1);
  const std::uint64_t populations = c.populations64.size() + c.populations32.size();
  sum.add("populations.size", &populations, 1);
  sum.add("populations", c.populations64);
  sum.add("populations", c.populations32);
  const auto& d = c.diagnostics;
  const std::uint64_t shape[2] = {d.columns.size(), d.rows.size()};
  sum.add("diagnostics.shape", shape, 2);
  for (std::size_t k = 0; k < d.columns.size(); ++k) {
    const std::string key = "diagnostics." + std::to_string(k);
    sum.add(key + ".name", d.columns[k]);
    sum.add(key + ".units", k < d.units.size() ? d.units[k] : std::string("1"));
    for (std::size_t r = 0; r < d.rows.size(); ++r) sum.add(key, &d.rows[r][k], 1, r);
  }
  auto add_state = [&](const auto& arrays, const char* kind) {
    const std::uint64_t count = arrays.size();
    sum.add(std::string("state.") + kind, &count, 1);
    for (const auto& [name, v] : arrays) {
      const std::uint64_t n = v.size();
      sum.add("state." + name + ".size", &n, 1);
      sum.add("state." + name, v);
    }
  };
  add_state(c.state.real, "real");
  add_state(c.state.integer, "integer");
  return sum.value();
}

}  // namespace

void write_run_data(const std::string& path, const TimeSeries& diagnostics,
                    const RunAttributes& attrs, const std::vector<NamedTable>& tables) {
  write_file(path, [&](hid_t f) {
    write_attributes(f, attrs);
    write_series(f, diagnostics);
    for (const auto& t : tables) {
      write_series(f, *t.table, t.name);
      Handle group(H5Gopen2(f, t.name.c_str(), H5P_DEFAULT), H5Gclose, "group " + t.name);
      write_attribute(group, "legend", t.legend);
    }
  });
}

void write_checkpoint(const std::string& path, const CheckpointData& c) {
  write_file(path, [&](hid_t f) {
    write_attributes(f, c.attrs);
    write_attribute(f, "format", std::string(kCheckpointFormat));
    const std::uint64_t checksum = checksum_of(c);
    write_attribute(f, "checksum", &checksum, 1);
    write_attribute(f, "step", &c.step, 1);
    write_attribute(f, "cells", c.cells.data(), 3);
    write_attribute(f, "precision", std::string(c.single_precision ? "single" : "double"));
    if (c.single_precision)
      write_dataset(f, "populations", c.populations32.data(), c.populations32.size());
    else
      write_dataset(f, "populations", c.populations64.data(), c.populations64.size());
    write_series(f, c.diagnostics);
    // the particles' side of a coupled run: /state/<part>.<name> ('/' in a name becomes '.')
    Handle group(H5Gcreate2(f, "state", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                 "group state");
    auto flat = [](std::string name) {
      std::replace(name.begin(), name.end(), '/', '.');
      return name;
    };
    for (const auto& [name, v] : c.state.real) {
      if (c.state.integer.count(name))
        throw IoError("checkpoint state '" + name + "' is both a real and an integer array");
      write_dataset(group, flat(name), v.data(), v.size());
    }
    for (const auto& [name, v] : c.state.integer)
      write_dataset(group, flat(name), v.data(), v.size());
  });
}

namespace {

CheckpointData read_checkpoint_data(const std::string& path) {
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open '" + path + "'");
  CheckpointData c;
  if (read_string_attribute(file, "format") != kCheckpointFormat)
    throw IoError("its format attribute is not '" + std::string(kCheckpointFormat) +
                  "' (a damaged file, or one from a cloglb without checkpoint checksums)");
  const std::uint64_t stored = read_attribute<std::uint64_t>(file, "checksum").at(0);
  c.attrs.case_name = read_string_attribute(file, "case");
  c.attrs.dx_m = read_attribute<double>(file, "dx_m").at(0);
  c.attrs.dt_s = read_attribute<double>(file, "dt_s").at(0);
  c.step = read_attribute<std::int64_t>(file, "step").at(0);
  const auto cells = read_attribute<int>(file, "cells");
  for (int i = 0; i < 3; ++i) c.cells[i] = cells.at(i);
  c.single_precision = read_string_attribute(file, "precision") == "single";
  if (c.single_precision)
    c.populations32 = read_dataset<float>(file, "populations");
  else
    c.populations64 = read_dataset<double>(file, "populations");
  c.diagnostics = read_series(file);
  if (H5Lexists(file, "state", H5P_DEFAULT) > 0) {
    Handle group(H5Gopen2(file, "state", H5P_DEFAULT), H5Gclose, "group state");
    H5G_info_t info;
    check(H5Gget_info(group, &info), "group info");
    for (hsize_t i = 0; i < info.nlinks; ++i) {
      char name[256];
      if (H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name,
                             H5P_DEFAULT) < 0)
        throw IoError("HDF5: name of state " + std::to_string(i) + " unreadable");
      Handle set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose, std::string("open ") + name);
      Handle type(H5Dget_type(set), H5Tclose, std::string("type of ") + name);
      std::string key = name;
      std::replace(key.begin(), key.end(), '.', '/');
      if (H5Tget_class(type) == H5T_INTEGER)
        c.state.integer[key] = read_dataset<std::int64_t>(group, name);
      else
        c.state.real[key] = read_dataset<double>(group, name);
    }
  }
  if (checksum_of(c) != stored) throw IoError("the stored checksum does not match its contents");
  return c;
}

}  // namespace

CheckpointData read_checkpoint(const std::string& path) {
  if (!std::filesystem::exists(path)) throw IoError(path + ": no such checkpoint file");
  const QuietErrors quiet;
  const hid_t probe = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (probe < 0) throw IoError(path + ": not an HDF5 file (or a damaged one)");
  const bool has_format = H5Aexists(probe, "format") > 0;
  H5Fclose(probe);
  if (!has_format)
    throw IoError(path + ": not a cloglb checkpoint (no format attribute '" + kCheckpointFormat +
                  "')");
  try {
    return read_checkpoint_data(path);
  } catch (const std::exception& e) {
    // a damaged header, an unreadable dataset, a length the file cannot hold, a wrong checksum
    throw IoError(path + ": corrupt checkpoint (" + e.what() +
                  "); restart from an earlier copy, or run the case from its start");
  }
}

}  // namespace cloglb::io
