#pragma once
// HDF5 output of time series (one file per run), readable by h5py, h5dump and
// ParaView's HDF5 readers. Layout:
//   /                  attributes: provenance (strings) — scene, commit, build...
//   /series/<name>/    one group per series (e.g. "capsule0")
//     <column>         1-D float64 dataset, chunked and unlimited, one value per row
// Rows are buffered in memory as the run goes and reach the file in one write
// per column at SeriesWriter::commit() (a run commits at its checkpoints):
// between commits the file is not touched, so a crash leaves it as at the
// last commit + Hdf5File::flush().
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace softpair::io {

class Hdf5File {
 public:
  // Creates a new file; refuses to overwrite an existing one (outputs of an
  // earlier run are never clobbered), unless `overwrite`.
  static Hdf5File create(const std::string& path, bool overwrite = false);
  static Hdf5File openReadOnly(const std::string& path);
  static Hdf5File openReadWrite(const std::string& path);
  Hdf5File(Hdf5File&&) noexcept;
  Hdf5File& operator=(Hdf5File&&) noexcept;
  ~Hdf5File();

  void setAttribute(const std::string& name, const std::string& value);  // on the root group
  void setAttribute(const std::string& name, double value);
  std::string stringAttribute(const std::string& name) const;
  double numberAttribute(const std::string& name) const;
  bool hasAttribute(const std::string& name) const;
  void removeAttribute(const std::string& name);  // no-op when absent
  void flush();
  long long handle() const { return id_; }
  const std::string& path() const { return path_; }

 private:
  Hdf5File(long long id, std::string path) : id_(id), path_(std::move(path)) {}
  long long id_ = -1;
  std::string path_;
};

// Appends rows of named columns to /series/<name>.
class SeriesWriter {
 public:
  SeriesWriter(Hdf5File& file, const std::string& name, const std::vector<std::string>& columns);
  SeriesWriter(SeriesWriter&&) = default;
  SeriesWriter& operator=(SeriesWriter&&) = default;
  ~SeriesWriter();  // commits what is buffered (errors are swallowed: call commit() to see them)
  void append(const std::vector<double>& row);  // one value per column, in order (buffered)
  void commit();                                // write the buffered rows to the file
  void truncate(long rows);                     // drop committed rows past `rows` (resume); nothing may be buffered
  long rows() const { return rows_ + long(pending_.size()); }  // committed + buffered
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  Hdf5File* file_;
  std::string group_;
  std::vector<std::string> columns_;
  long rows_ = 0;                             // rows in the file
  std::vector<std::vector<double>> pending_;  // rows not yet written
};

// Capsule surfaces over time for figures drawn from the mesh (Fig. 6: the
// capsules' outlines): /meshes/<name>/positions, float32 [snapshot][vertex][3]
// (lattice units), /meshes/<name>/time (scene time), and the triangles once,
// /meshes/<name>/faces int32 [face][3]. Buffered and committed like a series.
class MeshSeriesWriter {
 public:
  MeshSeriesWriter(Hdf5File& file, const std::string& name, const std::vector<std::array<int, 3>>& faces,
                   std::size_t vertices);
  MeshSeriesWriter(MeshSeriesWriter&&) = default;
  MeshSeriesWriter& operator=(MeshSeriesWriter&&) = default;
  ~MeshSeriesWriter();
  void append(double time, const std::vector<std::array<double, 3>>& positions);  // buffered
  void commit();
  void truncate(long snapshots);  // resume: drop committed snapshots past `snapshots`
  long snapshots() const { return rows_ + long(pending_time_.size()); }

 private:
  Hdf5File* file_;
  std::string group_;
  std::size_t vertices_;
  long rows_ = 0;
  std::vector<double> pending_time_;
  std::vector<float> pending_xyz_;
};

struct MeshSeries {
  std::vector<double> time;
  std::vector<std::vector<std::array<double, 3>>> positions;  // per snapshot
  std::vector<std::array<int, 3>> faces;
};
// Throws naming the group when absent.
MeshSeries readMeshSeries(const Hdf5File& file, const std::string& name);
bool hasMeshSeries(const Hdf5File& file, const std::string& name);

// All columns of /series/<name>.
std::map<std::string, std::vector<double>> readSeries(const Hdf5File& file, const std::string& name);
// The names of the links in a group of the file, in name order (empty if the group is absent).
std::vector<std::string> groupMembers(const Hdf5File& file, const std::string& group);
std::vector<std::string> seriesNames(const Hdf5File& file);

}  // namespace softpair::io
