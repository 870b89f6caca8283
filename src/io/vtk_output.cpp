#include "io/vtk_output.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <cerrno>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <ostream>

#include "core/error.hpp"
#include "io/output_files.hpp"

namespace cloglb::io {

namespace {

void add_time(vtkDataObject* data, double time_s) {
  vtkNew<vtkDoubleArray> t;
  t->SetName("TimeValue");
  t->InsertNextValue(time_s);
  data->GetFieldData()->AddArray(t);
}

// VTK writes to a temporary name; the rename makes the file appear complete or not at all. VTK's
// Write() can return success after a failed write (it reports a full disk on its error stream and
// in its error code), so the error code and the file's existence are checked as well.
template <class Writer>
void write_then_rename(Writer* w, const std::string& path) {
  const std::string tmp = temporary_path(path);
  w->SetFileName(tmp.c_str());
  w->SetDataModeToAppended();
  w->SetCompressorTypeToZLib();
  errno = 0;
  const int ok = w->Write();
  const int err = errno;
  const unsigned long code = w->GetErrorCode();
  std::error_code ec;
  if (ok != 1 || code != vtkErrorCode::NoError || !std::filesystem::exists(tmp, ec))
    fail_write(path, tmp,
               std::string("VTK: ") +
                   (code != vtkErrorCode::NoError ? vtkErrorCode::GetStringFromErrorCode(code)
                                                  : "the writer failed"),
               err);
  commit_temporary(tmp, path);
}

}  // namespace

void write_fluid_vti(const std::string& path, const lbm::Fluid& fluid, const Units& units,
                     const FluidFields& fields, double time_s) {
  const auto& g = fluid.grid();
  const auto& n = g.n;
  const auto& o = fluid.block().offset;
  vtkNew<vtkImageData> image;
  // points; the lattice cells are VTK cells; a block's piece sits at its place in the grid
  image->SetExtent(o[0], o[0] + n[0], o[1], o[1] + n[1], o[2], o[2] + n[2]);
  image->SetSpacing(units.dx(), units.dx(), units.dx());
  image->SetOrigin(0, 0, 0);
  const vtkIdType cells = vtkIdType(g.interior_cells());
  const auto& rho = fluid.density();
  const auto& u = fluid.velocity();
  auto for_cells = [&](auto&& fn) {
    vtkIdType c = 0;
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) fn(c++, g.interior(i, j, k));
  };
  if (fields.velocity) {
    vtkNew<vtkDoubleArray> v;
    v->SetName("velocity_m_s");
    v->SetNumberOfComponents(3);
    v->SetNumberOfTuples(cells);
    for_cells([&](vtkIdType c, std::int64_t x) {
      const double t[3] = {units.velocity_to_si(u[x]), units.velocity_to_si(u[g.ncell + x]),
                           units.velocity_to_si(u[2 * g.ncell + x])};
      v->SetTuple(c, t);
    });
    image->GetCellData()->AddArray(v);
  }
  if (fields.pressure) {
    vtkNew<vtkDoubleArray> p;
    p->SetName("pressure_Pa");
    p->SetNumberOfTuples(cells);
    for_cells([&](vtkIdType c, std::int64_t x) {
      const bool fluid_cell = fluid.cell_type(x) == lbm::CellType::fluid;
      p->SetValue(c, fluid_cell ? units.pressure_to_si((rho[x] - 1.0) / 3.0) : 0.0);
    });
    image->GetCellData()->AddArray(p);
  }
  if (fields.flags) {
    vtkNew<vtkUnsignedCharArray> f;
    f->SetName("flags");
    f->SetNumberOfTuples(cells);
    for_cells(
        [&](vtkIdType c, std::int64_t x) { f->SetValue(c, std::uint8_t(fluid.cell_type(x))); });
    image->GetCellData()->AddArray(f);
  }
  add_time(image, time_s);
  vtkNew<vtkXMLImageDataWriter> w;
  w->SetInputData(image);
  write_then_rename(w.GetPointer(), path);
}

void write_fluid_pvti(const std::string& path, const std::vector<FluidPiece>& pieces,
                      const std::array<int, 3>& cells, const Units& units,
                      const FluidFields& fields) {
  write_atomically(path, [&](std::ostream& os) {
    os << std::setprecision(17);
    os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PImageData\" version=\"1.0\" "
          "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
       << "  <PImageData WholeExtent=\"0 " << cells[0] << " 0 " << cells[1] << " 0 " << cells[2]
       << "\" GhostLevel=\"0\" Origin=\"0 0 0\" Spacing=\"" << units.dx() << ' ' << units.dx()
       << ' ' << units.dx() << "\">\n    <PCellData>\n";
    if (fields.velocity)
      os << "      <PDataArray type=\"Float64\" Name=\"velocity_m_s\" NumberOfComponents=\"3\"/>\n";
    if (fields.pressure) os << "      <PDataArray type=\"Float64\" Name=\"pressure_Pa\"/>\n";
    if (fields.flags) os << "      <PDataArray type=\"UInt8\" Name=\"flags\"/>\n";
    os << "    </PCellData>\n";
    for (const FluidPiece& p : pieces)
      os << "    <Piece Extent=\"" << p.first[0] << ' ' << p.first[0] + p.cells[0] << ' '
         << p.first[1] << ' ' << p.first[1] + p.cells[1] << ' ' << p.first[2] << ' '
         << p.first[2] + p.cells[2] << "\" Source=\"" << p.file << "\"/>\n";
    os << "  </PImageData>\n</VTKFile>\n";
  });
}

void write_boxes_vtp(const std::string& path, const std::vector<geometry::Box>& boxes) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();  // micrometre features in metres: keep full precision
  vtkNew<vtkCellArray> quads;
  // corner c has x from bit 0, y from bit 1, z from bit 2; faces listed counter-clockwise outward
  static const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                  {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& b : boxes) {
    const vtkIdType base = points->GetNumberOfPoints();
    for (int c = 0; c < 8; ++c)
      points->InsertNextPoint(c & 1 ? b.hi.x() : b.lo.x(), c & 2 ? b.hi.y() : b.lo.y(),
                              c & 4 ? b.hi.z() : b.lo.z());
    for (const auto& f : faces) {
      const vtkIdType ids[4] = {base + f[0], base + f[1], base + f[2], base + f[3]};
      quads->InsertNextCell(4, ids);
    }
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetPolys(quads);
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetInputData(poly);
  write_then_rename(w.GetPointer(), path);
}

void write_particles_vtp(const std::string& path, double time_s, const dem::Particles* particles,
                         const ParticleNotes& notes) {
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkDoubleArray> radius, velocity, omega, id, speed, state, cluster, deposited, mean_speed;
  mean_speed->SetName("mean_speed_m_s");
  speed->SetName("speed_m_s");
  state->SetName("state");
  cluster->SetName("cluster");
  deposited->SetName("deposited");
  radius->SetName("radius_m");
  velocity->SetName("velocity_m_s");
  velocity->SetNumberOfComponents(3);
  omega->SetName("angular_velocity_rad_s");
  omega->SetNumberOfComponents(3);
  id->SetName("id");
  const std::size_t n = particles ? particles->size() : 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = *particles;
    const vtkIdType k =
        points->InsertNextPoint(p.position[0][i], p.position[1][i], p.position[2][i]);
    verts->InsertNextCell(1, &k);
    radius->InsertNextValue(p.radius[i]);
    velocity->InsertNextTuple3(p.velocity[0][i], p.velocity[1][i], p.velocity[2][i]);
    omega->InsertNextTuple3(p.omega[0][i], p.omega[1][i], p.omega[2][i]);
    id->InsertNextValue(double(p.id[i]));
    speed->InsertNextValue(std::sqrt(p.velocity[0][i] * p.velocity[0][i] +
                                     p.velocity[1][i] * p.velocity[1][i] +
                                     p.velocity[2][i] * p.velocity[2][i]));
    // notes of the last analysis; a particle inserted since has none yet (bulk, its own cluster)
    const bool noted = notes.state && i < notes.state->size();
    state->InsertNextValue(noted ? (*notes.state)[i] : 0);
    cluster->InsertNextValue(noted ? double((*notes.cluster)[i]) : double(p.id[i]));
    deposited->InsertNextValue(noted ? (*notes.deposited)[i] : 0);
    mean_speed->InsertNextValue(noted ? (*notes.mean_speed)[i] : speed->GetValue(vtkIdType(i)));
  }
  poly->SetPoints(points);
  poly->SetVerts(verts);
  for (auto* a : {radius.GetPointer(), velocity.GetPointer(), omega.GetPointer(), id.GetPointer(),
                  speed.GetPointer()})
    poly->GetPointData()->AddArray(a);
  if (notes.state)
    for (auto* a : {state.GetPointer(), cluster.GetPointer(), deposited.GetPointer(),
                    mean_speed.GetPointer()})
      poly->GetPointData()->AddArray(a);
  add_time(poly, time_s);
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetInputData(poly);
  write_then_rename(w.GetPointer(), path);
}

PvdSeries::PvdSeries(std::string directory, std::string name,
                     std::vector<std::pair<double, std::string>> earlier)
    : directory_(std::move(directory)), name_(std::move(name)), entries_(std::move(earlier)) {}

void PvdSeries::add(double time_s, const std::string& file_name) {
  entries_.emplace_back(time_s, file_name);
  write();
}

void PvdSeries::write() const {
  const std::string path = (std::filesystem::path(directory_) / (name_ + ".pvd")).string();
  write_atomically(path, [&](std::ostream& os) {
    os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n"
       << std::setprecision(12);
    for (const auto& [t, f] : entries_)
      os << "    <DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << f << "\"/>\n";
    os << "  </Collection>\n</VTKFile>\n";
  });
}

}  // namespace cloglb::io
