#include "geometry/devices.hpp"

#include <algorithm>
#include <stdexcept>

namespace cloglb::geometry {

Device build_device(const DeviceParams& p) {
  if (p.channels < 1 || p.rows < 1 || !(p.pore_width > 0) || !(p.pillar_side > 0) ||
      !(p.depth > 0) || p.inlet_length < 0 || p.outlet_length < 0)
    throw std::invalid_argument("device: channels and rows >= 1, lengths > 0");
  Device d;
  d.params = p;
  const double w = p.pore_width, s = p.pillar_side, pitch = w + s;
  const double width = p.channels * w + (p.channels - 1) * s;
  const double region = p.rows * s + (p.rows - 1) * w;  // pillar region along y
  d.size = {width, p.outlet_length + region + p.inlet_length, p.depth};
  d.pillar_bottom_y = p.outlet_length;
  d.pillar_top_y = p.outlet_length + region;

  auto add_pillar = [&](double x0, double x1, double y0, double y1) {
    x0 = std::max(x0, 0.0), x1 = std::min(x1, width);
    if (x1 - x0 <= 1e-12 * width) return;
    d.pillars.push_back({Vec3(x0, y0, 0), Vec3(x1, y1, p.depth)});
  };
  if (p.kind == DeviceKind::straight) {
    // channel walls running the whole pillar region: one gate in the middle
    for (int c = 0; c + 1 < p.channels; ++c)
      add_pillar(w + c * pitch, w + c * pitch + s, d.pillar_bottom_y, d.pillar_top_y);
    d.gate_y.push_back(0.5 * (d.pillar_bottom_y + d.pillar_top_y));
  } else {
    for (int r = 0; r < p.rows; ++r) {
      // row 0 is the first the flow meets (at the top)
      const double y1 = d.pillar_top_y - r * pitch, y0 = y1 - s;
      // staggered: odd rows shift by half a pitch, so their pillars touch the side walls
      const double shift = (p.kind == DeviceKind::staggered && r % 2 == 1) ? -0.5 * pitch : 0.0;
      for (int c = -1; c <= p.channels; ++c) {
        const double x0 = w + c * pitch + shift;
        add_pillar(x0, x0 + s, y0, y1);
      }
      d.gate_y.push_back(0.5 * (y0 + y1));
    }
  }
  for (const Box& b : d.pillars) {
    d.solids.add(b);
    d.walls.add(b);
  }
  d.walls.add(HalfSpace{Vec3(0, 0, 0), Vec3(1, 0, 0)});
  d.walls.add(HalfSpace{Vec3(width, 0, 0), Vec3(-1, 0, 0)});
  if (p.depth_walls) {
    d.walls.add(HalfSpace{Vec3(0, 0, 0), Vec3(0, 0, 1)});
    d.walls.add(HalfSpace{Vec3(0, 0, p.depth), Vec3(0, 0, -1)});
  }
  return d;
}

}  // namespace cloglb::geometry
