#pragma once
// The fixed rectangle a case's particles live in. Cases build it, the decomposition grids it,
// and a particle outside it has left the domain; a plain value, so that none of them has to
// import another to share it.

namespace mpsflume {

struct DomainBox {
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
  bool contains(double x, double y) const { return x >= xmin && x < xmax && y >= ymin && y < ymax; }
};

}  // namespace mpsflume
