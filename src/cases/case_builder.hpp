#pragma once
// Shared pieces of the geometry builders: a lattice sink that gives every candidate
// particle a global id and keeps a deterministic share of them on each rank (the
// decomposition then moves them to their owners), and the case description.

#include <cstdint>
#include <string>

#include "core/domain_box.hpp"
#include "core/particles.hpp"

namespace mpsflume {

class LatticeSink {
 public:
  LatticeSink(Particles &p, int rank, int size) : p_(p), rank_(rank), size_(size) {}
  // Every rank sees every candidate in the same order, so ids agree across ranks and
  // across rank counts; each keeps one in `size`.
  void add(double x, double y, std::int32_t kind) { add(x, y, 0.0, 0.0, kind); }
  // A candidate that starts moving (u, v) (m/s).
  void add(double x, double y, double u, double v, std::int32_t kind) {
    if (next_id_ % size_ == rank_) p_.push_back(x, y, u, v, kind, next_id_);
    ++next_id_;
  }
  std::int64_t count_global() const { return next_id_; }

 private:
  Particles &p_;
  int rank_, size_;
  std::int64_t next_id_ = 0;
};

struct CaseGeometry {
  DomainBox box;        // particles outside it have left the domain
  std::string summary;  // one line for the run log
  // The fastest flow the case can make before it has made it (m/s): 2 sqrt(g D) over water
  // D deep (the dam-break front; above any wave's celerity in that depth), the drop's start
  // speed at its rim. The step cap -dt_max_courant reads it, so that the step follows d0
  // before the flow is fast enough for the Courant limit to act. 0: no such cap.
  double reference_speed = 0.0;
};

}  // namespace mpsflume
