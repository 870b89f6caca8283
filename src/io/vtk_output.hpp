#pragma once
// ParaView output through the VTK library (docs/design.md section 7): the fluid as vtkImageData
// (.vti, cell data), the geometry as polydata once, particles as polydata (.vtp), and one .pvd
// collection per series so ParaView opens a whole run in one click. Every file is written under a
// temporary name and renamed when complete. Array names carry their SI units.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/units.hpp"
#include "dem/particles.hpp"
#include "geometry/primitives.hpp"
#include "lbm/fluid.hpp"

namespace cloglb::io {

struct FluidFields {
  bool velocity = true;  // "velocity_m_s", 3 components
  bool pressure = true;  // "pressure_Pa", relative to the reference pressure
  bool flags = true;     // "flags": 0 fluid, 1 solid
};

// Writes the fluid's last moments (Fluid::step(true)) as cell data on the interior grid (of a
// distributed grid: this block's piece, at its extent in the whole).
void write_fluid_vti(const std::string& path, const lbm::Fluid& fluid, const Units& units,
                     const FluidFields& fields, double time_s);
// The index of a distributed grid's pieces (.pvti): ParaView reads the pieces as one image.
struct FluidPiece {
  std::string file;  // relative to the index
  std::array<int, 3> first, cells;
};
void write_fluid_pvti(const std::string& path, const std::vector<FluidPiece>& pieces,
                      const std::array<int, 3>& cells, const Units& units,
                      const FluidFields& fields);

// Closed surfaces of boxes (the pillars), one polydata.
void write_boxes_vtp(const std::string& path, const std::vector<geometry::Box>& boxes);

// What the fouling analysis says of each particle, in the particles' order: its state
// (0 bulk, 1/2 secondary/primary minimum of a wall, 3/4 of another particle), its cluster (the
// smallest id of its members) and whether it is deposited.
struct ParticleNotes {
  const std::vector<int>* state = nullptr;
  const std::vector<std::int64_t>* cluster = nullptr;
  const std::vector<char>* deposited = nullptr;
  const std::vector<double>* mean_speed = nullptr;  // m/s, averaged as the deposits are judged
};

// Particles as vertices with id, radius, velocity, speed and angular velocity, and the notes when
// given (empty polydata when `particles` is null, so a fluid-only run still has the series).
void write_particles_vtp(const std::string& path, double time_s, const dem::Particles* particles,
                         const ParticleNotes& notes = {});

// A ParaView collection: each add() rewrites `<dir>/<name>.pvd` atomically. `earlier` are the
// (time, file) entries a restarted run continues from.
class PvdSeries {
 public:
  PvdSeries(std::string directory, std::string name,
            std::vector<std::pair<double, std::string>> earlier = {});
  void add(double time_s, const std::string& file_name);
  void write() const;

 private:
  std::string directory_, name_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace cloglb::io
