#include "io/snapshots.hpp"

#include <hdf5.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "io/files.hpp"

namespace softpair::io {

namespace {

void writeDataset(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type, const std::vector<hsize_t>& dims,
                  const void* data) {
  if (H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0) H5Ldelete(loc, name.c_str(), H5P_DEFAULT);
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t space = H5Screate_simple(int(dims.size()), dims.data(), nullptr);
  hid_t d = H5Dcreate2(loc, name.c_str(), file_type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t st = d < 0 ? -1 : H5Dwrite(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  if (d >= 0) H5Dclose(d);
  H5Sclose(space);
  H5Pclose(lcpl);
  if (st < 0) throw std::runtime_error("HDF5: cannot write dataset " + name);
}

std::string snapshotName(long step) { return "/snapshots/step_" + std::to_string(step); }

}  // namespace

SnapshotWriter::SnapshotWriter(const std::string& dir, const std::array<long, 3>& nodes,
                               const std::vector<std::vector<membrane::Face>>& capsule_faces, bool resume)
    : dir_(dir),
      nodes_(nodes),
      file_(resume && std::filesystem::exists(std::filesystem::path(dir) / "fields.h5")
                ? Hdf5File::openReadWrite((std::filesystem::path(dir) / "fields.h5").string())
                : Hdf5File::create((std::filesystem::path(dir) / "fields.h5").string(), resume)) {
  for (std::size_t c = 0; c < capsule_faces.size(); ++c) {
    std::vector<int> flat;
    for (const auto& f : capsule_faces[c]) flat.insert(flat.end(), f.begin(), f.end());
    faces_.push_back(int(capsule_faces[c].size()));
    writeDataset(file_.handle(), "/capsule" + std::to_string(c) + "/faces", H5T_STD_I32LE, H5T_NATIVE_INT,
                 {hsize_t(capsule_faces[c].size()), 3}, flat.data());
  }
  vertices_.assign(capsule_faces.size(), 0);
  for (std::size_t c = 0; c < capsule_faces.size(); ++c) vertices_[c] = 0;
  if (resume && H5Lexists(file_.handle(), "/snapshots", H5P_DEFAULT) > 0) {
    // Snapshots already on disk (the XDMF lists them again); their vertex
    // counts equal the rest mesh's.
    hid_t g = H5Gopen2(file_.handle(), "/snapshots", H5P_DEFAULT);
    for (const std::string& name : groupMembers(file_, "/snapshots")) {
      if (name.rfind("step_", 0) != 0) continue;
      double t = 0;
      hid_t d = H5Dopen2(g, (name + "/time").c_str(), H5P_DEFAULT);
      if (d >= 0) {
        H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &t);
        H5Dclose(d);
      }
      steps_.push_back(std::stol(name.substr(5)));
      times_.push_back(t);
    }
    H5Gclose(g);
  }
}

void SnapshotWriter::forgetAfter(long step) {
  std::vector<long> s;
  std::vector<double> t;
  for (std::size_t k = 0; k < steps_.size(); ++k)
    if (steps_[k] <= step) {
      s.push_back(steps_[k]);
      t.push_back(times_[k]);
    }
  steps_ = s;
  times_ = t;
}

void SnapshotWriter::write(long step, double time, const lattice::Fluid& fluid,
                           const std::vector<std::vector<membrane::Vec3>>& capsule_vertices) {
  const long nx = nodes_[0], ny = nodes_[1], nz = nodes_[2];
  std::vector<lattice::Vec3> u;
  fluid.velocityBox({0, 0, 0}, {nx, ny, nz}, u);
  std::vector<float> rho(std::size_t(nx * ny * nz)), vel(3 * rho.size());
  for (long z = 0; z < nz; ++z)
    for (long y = 0; y < ny; ++y)
      for (long x = 0; x < nx; ++x) {
        const std::size_t i = std::size_t((z * ny + y) * nx + x);
        rho[i] = float(fluid.density(x, y, z));
        for (int a = 0; a < 3; ++a) vel[3 * i + a] = float(u[i][a]);
      }
  const std::string g = snapshotName(step);
  writeDataset(file_.handle(), g + "/density", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT,
               {hsize_t(nz), hsize_t(ny), hsize_t(nx)}, rho.data());
  writeDataset(file_.handle(), g + "/velocity", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT,
               {hsize_t(nz), hsize_t(ny), hsize_t(nx), 3}, vel.data());
  writeDataset(file_.handle(), g + "/time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {1}, &time);
  for (std::size_t c = 0; c < capsule_vertices.size(); ++c) {
    std::vector<double> flat;
    for (const auto& v : capsule_vertices[c]) flat.insert(flat.end(), {v[0], v[1], v[2]});
    vertices_[c] = int(capsule_vertices[c].size());
    writeDataset(file_.handle(), g + "/capsule" + std::to_string(c) + "/vertices", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                 {hsize_t(capsule_vertices[c].size()), 3}, flat.data());
  }
  file_.flush();
  const auto it = std::find(steps_.begin(), steps_.end(), step);
  if (it == steps_.end()) {
    steps_.push_back(step);
    times_.push_back(time);
  }
  // Keep the list in step order (resumed runs find theirs on disk).
  std::vector<std::size_t> order(steps_.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return steps_[a] < steps_[b]; });
  std::vector<long> s;
  std::vector<double> t;
  for (auto k : order) {
    s.push_back(steps_[k]);
    t.push_back(times_[k]);
  }
  steps_ = s;
  times_ = t;
  writeXdmf();
}

void SnapshotWriter::writeXdmf() const {
  std::ostringstream x;
  {
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n <Domain>\n"
      << "  <Grid Name=\"run\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    const long nx = nodes_[0], ny = nodes_[1], nz = nodes_[2];
    for (std::size_t k = 0; k < steps_.size(); ++k) {
      const std::string g = "fields.h5:" + snapshotName(steps_[k]);
      x << "   <Grid Name=\"t" << k << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
        << "    <Time Value=\"" << times_[k] << "\"/>\n"
        << "    <Grid Name=\"fluid\" GridType=\"Uniform\">\n"
        << "     <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << nz << " " << ny << " " << nx << "\"/>\n"
        << "     <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
        << "      <DataItem Dimensions=\"3\" Format=\"XML\">0 0 0</DataItem>\n"
        << "      <DataItem Dimensions=\"3\" Format=\"XML\">1 1 1</DataItem>\n     </Geometry>\n"
        << "     <Attribute Name=\"density\" AttributeType=\"Scalar\" Center=\"Node\">\n"
        << "      <DataItem Dimensions=\"" << nz << " " << ny << " " << nx
        << "\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">" << g << "/density</DataItem>\n     </Attribute>\n"
        << "     <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n"
        << "      <DataItem Dimensions=\"" << nz << " " << ny << " " << nx
        << " 3\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">" << g << "/velocity</DataItem>\n     </Attribute>\n"
        << "    </Grid>\n";
      for (std::size_t c = 0; c < faces_.size(); ++c)
        x << "    <Grid Name=\"capsule" << c << "\" GridType=\"Uniform\">\n"
          << "     <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << faces_[c] << "\">\n"
          << "      <DataItem Dimensions=\"" << faces_[c] << " 3\" NumberType=\"Int\" Format=\"HDF\">fields.h5:/capsule" << c
          << "/faces</DataItem>\n     </Topology>\n"
          << "     <Geometry GeometryType=\"XYZ\">\n"
          << "      <DataItem Dimensions=\"" << vertices_[c] << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << g
          << "/capsule" << c << "/vertices</DataItem>\n     </Geometry>\n    </Grid>\n";
      x << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  }
  writeFileAtomically((std::filesystem::path(dir_) / "fields.xmf").string(), x.str());
}

}  // namespace softpair::io
