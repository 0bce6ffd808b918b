#include "io/hdf5_series.hpp"

#include <hdf5.h>

#include <filesystem>
#include <stdexcept>

namespace softpair::io {

namespace {

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error("HDF5: " + what); }

// HDF5 prints its own error stack by default; we report errors ourselves.
struct QuietErrors {
  QuietErrors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const QuietErrors quiet;

hid_t groupFor(hid_t file, const std::string& path, bool create) {
  if (H5Lexists(file, path.c_str(), H5P_DEFAULT) > 0) return H5Gopen2(file, path.c_str(), H5P_DEFAULT);
  if (!create) fail("no group " + path);
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t g = H5Gcreate2(file, path.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Pclose(lcpl);
  if (g < 0) fail("cannot create group " + path);
  return g;
}

// The length of a dataset's first dimension.
hsize_t leadingExtent(hid_t g, const char* name) {
  hid_t d = H5Dopen2(g, name, H5P_DEFAULT);
  hid_t sp = H5Dget_space(d);
  hsize_t dims[3] = {0, 0, 0};
  H5Sget_simple_extent_dims(sp, dims, nullptr);
  H5Sclose(sp);
  H5Dclose(d);
  return dims[0];
}

}  // namespace

Hdf5File Hdf5File::create(const std::string& path, bool overwrite) {
  if (!overwrite && std::filesystem::exists(path)) fail(path + " exists; refusing to overwrite an earlier run's output");
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (id < 0) fail("cannot create " + path);
  return Hdf5File(id, path);
}

Hdf5File Hdf5File::openReadOnly(const std::string& path) {
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) fail("cannot open " + path + " (missing or not an HDF5 file)");
  return Hdf5File(id, path);
}

Hdf5File Hdf5File::openReadWrite(const std::string& path) {
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (id < 0) fail("cannot open " + path + " for writing");
  return Hdf5File(id, path);
}

Hdf5File::Hdf5File(Hdf5File&& o) noexcept : id_(o.id_), path_(std::move(o.path_)) { o.id_ = -1; }
Hdf5File& Hdf5File::operator=(Hdf5File&& o) noexcept {
  if (this != &o) {
    if (id_ >= 0) H5Fclose(id_);
    id_ = o.id_;
    path_ = std::move(o.path_);
    o.id_ = -1;
  }
  return *this;
}
Hdf5File::~Hdf5File() {
  if (id_ >= 0) H5Fclose(id_);
}

void Hdf5File::flush() {
  if (H5Fflush(id_, H5F_SCOPE_GLOBAL) < 0) fail("flush failed for " + path_);
}

void Hdf5File::setAttribute(const std::string& name, const std::string& value) {
  if (H5Aexists(id_, name.c_str()) > 0) H5Adelete(id_, name.c_str());
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t attr = H5Acreate2(id_, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t st = attr < 0 ? -1 : H5Awrite(attr, type, value.empty() ? "" : value.data());
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  if (st < 0) fail("cannot write attribute " + name);
}

void Hdf5File::setAttribute(const std::string& name, double value) {
  if (H5Aexists(id_, name.c_str()) > 0) H5Adelete(id_, name.c_str());
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t attr = H5Acreate2(id_, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t st = attr < 0 ? -1 : H5Awrite(attr, H5T_NATIVE_DOUBLE, &value);
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  if (st < 0) fail("cannot write attribute " + name);
}

std::string Hdf5File::stringAttribute(const std::string& name) const {
  hid_t attr = H5Aopen(id_, name.c_str(), H5P_DEFAULT);
  if (attr < 0) fail("no attribute " + name + " in " + path_);
  hid_t type = H5Aget_type(attr);
  std::string v(H5Tget_size(type), '\0');
  const herr_t st = H5Aread(attr, type, v.data());
  H5Tclose(type);
  H5Aclose(attr);
  if (st < 0) fail("cannot read attribute " + name);
  while (!v.empty() && v.back() == '\0') v.pop_back();
  return v;
}

double Hdf5File::numberAttribute(const std::string& name) const {
  hid_t attr = H5Aopen(id_, name.c_str(), H5P_DEFAULT);
  if (attr < 0) fail("no attribute " + name + " in " + path_);
  double v = 0;
  const herr_t st = H5Aread(attr, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(attr);
  if (st < 0) fail("cannot read attribute " + name);
  return v;
}

bool Hdf5File::hasAttribute(const std::string& name) const { return H5Aexists(id_, name.c_str()) > 0; }

void Hdf5File::removeAttribute(const std::string& name) {
  if (H5Aexists(id_, name.c_str()) > 0 && H5Adelete(id_, name.c_str()) < 0) fail("cannot remove attribute " + name);
}

SeriesWriter::SeriesWriter(Hdf5File& file, const std::string& name, const std::vector<std::string>& columns)
    : file_(&file), group_("/series/" + name), columns_(columns) {
  if (columns_.empty()) fail("series " + name + " needs at least one column");
  hid_t g = groupFor(file.handle(), group_, true);
  for (const auto& c : columns_) {
    if (H5Lexists(g, c.c_str(), H5P_DEFAULT) > 0) {  // appending to an existing series (resume)
      rows_ = long(leadingExtent(g, c.c_str()));
      continue;
    }
    // Small chunks, byte-shuffled and deflated (lossless): a run of a few
    // hundred rows costs tens of KB instead of a whole 8 KB chunk per column.
    const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = 256;
    hid_t space = H5Screate_simple(1, &zero, &unlimited);
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl, 1, &chunk);
    if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) {
      H5Pset_shuffle(dcpl);
      H5Pset_deflate(dcpl, 4);
    }
    hid_t d = H5Dcreate2(g, c.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    H5Pclose(dcpl);
    H5Sclose(space);
    if (d < 0) {
      H5Gclose(g);
      fail("cannot create dataset " + group_ + "/" + c);
    }
    H5Dclose(d);
  }
  H5Gclose(g);
}

SeriesWriter::~SeriesWriter() {
  try {
    commit();
  } catch (const std::exception&) {
  }
}

void SeriesWriter::append(const std::vector<double>& row) {
  if (row.size() != columns_.size())
    fail("series " + group_ + ": row has " + std::to_string(row.size()) + " values, expected " +
         std::to_string(columns_.size()));
  pending_.push_back(row);
}

// One extent change and one write per column for all buffered rows: per-row
// writes cost a dataset open, an extent change and metadata per value.
void SeriesWriter::commit() {
  if (pending_.empty()) return;
  hid_t g = groupFor(file_->handle(), group_, false);
  const hsize_t count = pending_.size(), offset = hsize_t(rows_), n = offset + count;
  std::vector<double> values(count);
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    for (std::size_t r = 0; r < count; ++r) values[r] = pending_[r][c];
    hid_t d = H5Dopen2(g, columns_[c].c_str(), H5P_DEFAULT);
    H5Dset_extent(d, &n);
    hid_t fs = H5Dget_space(d);
    H5Sselect_hyperslab(fs, H5S_SELECT_SET, &offset, nullptr, &count, nullptr);
    hid_t ms = H5Screate_simple(1, &count, nullptr);
    const herr_t st = H5Dwrite(d, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, values.data());
    H5Sclose(ms);
    H5Sclose(fs);
    H5Dclose(d);
    if (st < 0) {
      H5Gclose(g);
      fail("cannot append to " + group_ + "/" + columns_[c]);
    }
  }
  H5Gclose(g);
  rows_ = long(n);
  pending_.clear();
}

void SeriesWriter::truncate(long rows) {
  if (!pending_.empty()) fail("series " + group_ + ": truncate with uncommitted rows");
  if (rows < 0 || rows > rows_) fail("series " + group_ + ": cannot truncate to " + std::to_string(rows) + " rows");
  hid_t g = groupFor(file_->handle(), group_, false);
  for (const auto& c : columns_) {
    hid_t d = H5Dopen2(g, c.c_str(), H5P_DEFAULT);
    const hsize_t n = hsize_t(rows);
    const herr_t st = H5Dset_extent(d, &n);
    H5Dclose(d);
    if (st < 0) {
      H5Gclose(g);
      fail("cannot truncate " + group_ + "/" + c);
    }
  }
  H5Gclose(g);
  rows_ = rows;
}

std::map<std::string, std::vector<double>> readSeries(const Hdf5File& file, const std::string& name) {
  const std::string path = "/series/" + name;
  if (H5Lexists(file.handle(), "/series", H5P_DEFAULT) <= 0 || H5Lexists(file.handle(), path.c_str(), H5P_DEFAULT) <= 0)
    fail("no series " + name + " in " + file.path());
  hid_t g = H5Gopen2(file.handle(), path.c_str(), H5P_DEFAULT);
  H5G_info_t info;
  H5Gget_info(g, &info);
  std::map<std::string, std::vector<double>> out;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char buf[256];
    H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, buf, sizeof buf, H5P_DEFAULT);
    hid_t d = H5Dopen2(g, buf, H5P_DEFAULT);
    hid_t sp = H5Dget_space(d);
    hsize_t n = 0;
    H5Sget_simple_extent_dims(sp, &n, nullptr);
    std::vector<double> v(n);
    if (n) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(sp);
    H5Dclose(d);
    out[buf] = std::move(v);
  }
  H5Gclose(g);
  return out;
}

std::vector<std::string> groupMembers(const Hdf5File& file, const std::string& group) {
  std::vector<std::string> names;
  if (H5Lexists(file.handle(), group.c_str(), H5P_DEFAULT) <= 0) return names;
  hid_t g = H5Gopen2(file.handle(), group.c_str(), H5P_DEFAULT);
  H5G_info_t info;
  H5Gget_info(g, &info);
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    const ssize_t n = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    std::string name(n > 0 ? std::size_t(n) : 0, '\0');
    if (n > 0) H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), std::size_t(n) + 1, H5P_DEFAULT);
    names.push_back(std::move(name));
  }
  H5Gclose(g);
  return names;
}

std::vector<std::string> seriesNames(const Hdf5File& file) { return groupMembers(file, "/series"); }

namespace {
hid_t extendable(hid_t g, const char* name, hid_t type, int rank, const hsize_t* dims0, const hsize_t* maxd,
                 const hsize_t* chunk) {
  hid_t space = H5Screate_simple(rank, dims0, maxd);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, rank, chunk);
  if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) {
    H5Pset_shuffle(dcpl);
    H5Pset_deflate(dcpl, 4);
  }
  hid_t d = H5Dcreate2(g, name, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Pclose(dcpl);
  H5Sclose(space);
  return d;
}
}  // namespace

MeshSeriesWriter::MeshSeriesWriter(Hdf5File& file, const std::string& name,
                                   const std::vector<std::array<int, 3>>& faces, std::size_t vertices)
    : file_(&file), group_("/meshes/" + name), vertices_(vertices) {
  hid_t g = groupFor(file.handle(), group_, true);
  if (H5Lexists(g, "time", H5P_DEFAULT) > 0) {  // resume: append to what is there
    rows_ = long(leadingExtent(g, "time"));
    H5Gclose(g);
    return;
  }
  const hsize_t fd[2] = {faces.size(), 3};
  hid_t fsp = H5Screate_simple(2, fd, nullptr);
  hid_t df = H5Dcreate2(g, "faces", H5T_STD_I32LE, fsp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  std::vector<int> flat;
  for (const auto& f : faces) flat.insert(flat.end(), f.begin(), f.end());
  const herr_t st = df < 0 ? -1 : H5Dwrite(df, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, flat.data());
  if (df >= 0) H5Dclose(df);
  H5Sclose(fsp);
  const hsize_t z1 = 0, u1 = H5S_UNLIMITED, c1 = 64;
  hid_t dt = extendable(g, "time", H5T_IEEE_F64LE, 1, &z1, &u1, &c1);
  const hsize_t z3[3] = {0, vertices, 3}, u3[3] = {H5S_UNLIMITED, vertices, 3}, c3[3] = {1, vertices, 3};
  hid_t dp = extendable(g, "positions", H5T_IEEE_F32LE, 3, z3, u3, c3);
  if (dt >= 0) H5Dclose(dt);
  if (dp >= 0) H5Dclose(dp);
  H5Gclose(g);
  if (st < 0 || dt < 0 || dp < 0) fail("cannot create the mesh series " + group_);
}

MeshSeriesWriter::~MeshSeriesWriter() {
  try {
    commit();
  } catch (const std::exception&) {
  }
}

void MeshSeriesWriter::append(double time, const std::vector<std::array<double, 3>>& positions) {
  if (positions.size() != vertices_) fail("mesh series " + group_ + ": vertex count changed");
  pending_time_.push_back(time);
  for (const auto& p : positions)
    for (double v : p) pending_xyz_.push_back(float(v));
}

void MeshSeriesWriter::commit() {
  if (pending_time_.empty()) return;
  hid_t g = groupFor(file_->handle(), group_, false);
  const hsize_t count = pending_time_.size(), offset = hsize_t(rows_), n = offset + count;
  hid_t dt = H5Dopen2(g, "time", H5P_DEFAULT);
  H5Dset_extent(dt, &n);
  hid_t fs = H5Dget_space(dt);
  H5Sselect_hyperslab(fs, H5S_SELECT_SET, &offset, nullptr, &count, nullptr);
  hid_t ms = H5Screate_simple(1, &count, nullptr);
  herr_t st = H5Dwrite(dt, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, pending_time_.data());
  H5Sclose(ms);
  H5Sclose(fs);
  H5Dclose(dt);
  hid_t dp = H5Dopen2(g, "positions", H5P_DEFAULT);
  const hsize_t n3[3] = {n, vertices_, 3}, off3[3] = {offset, 0, 0}, cnt3[3] = {count, vertices_, 3};
  H5Dset_extent(dp, n3);
  fs = H5Dget_space(dp);
  H5Sselect_hyperslab(fs, H5S_SELECT_SET, off3, nullptr, cnt3, nullptr);
  ms = H5Screate_simple(3, cnt3, nullptr);
  if (st >= 0) st = H5Dwrite(dp, H5T_NATIVE_FLOAT, ms, fs, H5P_DEFAULT, pending_xyz_.data());
  H5Sclose(ms);
  H5Sclose(fs);
  H5Dclose(dp);
  H5Gclose(g);
  if (st < 0) fail("cannot append to " + group_);
  rows_ = long(n);
  pending_time_.clear();
  pending_xyz_.clear();
}

void MeshSeriesWriter::truncate(long snapshots) {
  if (!pending_time_.empty()) fail("mesh series " + group_ + ": truncate with uncommitted snapshots");
  if (snapshots < 0 || snapshots > rows_) fail("mesh series " + group_ + ": cannot truncate to " + std::to_string(snapshots));
  hid_t g = groupFor(file_->handle(), group_, false);
  hid_t dt = H5Dopen2(g, "time", H5P_DEFAULT);
  const hsize_t n = hsize_t(snapshots);
  herr_t st = H5Dset_extent(dt, &n);
  H5Dclose(dt);
  hid_t dp = H5Dopen2(g, "positions", H5P_DEFAULT);
  const hsize_t n3[3] = {n, vertices_, 3};
  if (st >= 0) st = H5Dset_extent(dp, n3);
  H5Dclose(dp);
  H5Gclose(g);
  if (st < 0) fail("cannot truncate " + group_);
  rows_ = snapshots;
}

bool hasMeshSeries(const Hdf5File& file, const std::string& name) {
  return H5Lexists(file.handle(), "/meshes", H5P_DEFAULT) > 0 &&
         H5Lexists(file.handle(), ("/meshes/" + name).c_str(), H5P_DEFAULT) > 0;
}

MeshSeries readMeshSeries(const Hdf5File& file, const std::string& name) {
  if (!hasMeshSeries(file, name)) fail("no mesh series /meshes/" + name + " in " + file.path());
  const std::string path = "/meshes/" + name;
  hid_t g = H5Gopen2(file.handle(), path.c_str(), H5P_DEFAULT);
  MeshSeries m;
  hid_t d = H5Dopen2(g, "time", H5P_DEFAULT);
  hid_t sp = H5Dget_space(d);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(sp, &n, nullptr);
  m.time.resize(n);
  if (n) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, m.time.data());
  H5Sclose(sp);
  H5Dclose(d);
  d = H5Dopen2(g, "faces", H5P_DEFAULT);
  sp = H5Dget_space(d);
  hsize_t fd[2] = {0, 0};
  H5Sget_simple_extent_dims(sp, fd, nullptr);
  std::vector<int> flat(fd[0] * 3);
  if (fd[0]) H5Dread(d, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, flat.data());
  for (hsize_t i = 0; i < fd[0]; ++i) m.faces.push_back({flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]});
  H5Sclose(sp);
  H5Dclose(d);
  d = H5Dopen2(g, "positions", H5P_DEFAULT);
  sp = H5Dget_space(d);
  hsize_t pd[3] = {0, 0, 0};
  H5Sget_simple_extent_dims(sp, pd, nullptr);
  std::vector<float> xyz(pd[0] * pd[1] * 3);
  if (pd[0]) H5Dread(d, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, xyz.data());
  for (hsize_t s = 0; s < pd[0]; ++s) {
    std::vector<std::array<double, 3>> v(pd[1]);
    for (hsize_t i = 0; i < pd[1]; ++i)
      for (int c = 0; c < 3; ++c) v[i][std::size_t(c)] = xyz[(s * pd[1] + i) * 3 + hsize_t(c)];
    m.positions.push_back(std::move(v));
  }
  H5Sclose(sp);
  H5Dclose(d);
  H5Gclose(g);
  return m;
}

}  // namespace softpair::io
