#pragma once
// The three microfluidic devices of the reference study (Lohaus et al., section 3.2, after
// Bacchin et al. 2014): straight parallel channels, connected channels between aligned square
// pillars, staggered square pillars. Flow runs "top to bottom", along -y; x spans the channels,
// z the depth (docs/design.md section 6). The paper gives no dimensions: every one is a parameter.
#include <array>
#include <string>
#include <vector>

#include "core/names.hpp"
#include "geometry/primitives.hpp"

namespace cloglb::geometry {

enum class DeviceKind { straight, connected, staggered };
inline constexpr Named<DeviceKind> kDeviceKindNames[] = {{DeviceKind::straight, "straight"},
                                                         {DeviceKind::connected, "connected"},
                                                         {DeviceKind::staggered, "staggered"}};

struct DeviceParams {
  DeviceKind kind = DeviceKind::connected;
  double pore_width = 20e-6;   // channel / gap width between pillars (m)
  double pillar_side = 20e-6;  // square pillar side; for straight: wall thickness between channels
  int channels = 4;            // parallel channels across x
  int rows = 5;          // pillar rows along y (straight: channel length = rows of pillars + gaps)
  double depth = 20e-6;  // z extent
  bool depth_walls = true;       // PDMS floor and lid (else periodic in z)
  double inlet_length = 40e-6;   // free space upstream of the pillars (at large y)
  double outlet_length = 40e-6;  // free space downstream (at small y)
};

struct Device {
  DeviceParams params;
  Vec3 size;                   // domain extent: x in [0, W], y in [0, L], z in [0, D]
  std::vector<Box> pillars;    // clipped to the domain
  Geometry walls;              // pillars + side walls (+ floor and lid): the DEM's walls
  Geometry solids;             // what fills cells: the pillars only (box walls are lattice faces)
  std::vector<double> gate_y;  // y of the mid-plane of each pillar row, where gap fluxes are taken
  double pillar_top_y = 0, pillar_bottom_y = 0;  // extent of the pillar region along y
};

Device build_device(const DeviceParams& p);

inline std::string to_string(DeviceKind k) { return name_of(kDeviceKindNames, k); }

}  // namespace cloglb::geometry
