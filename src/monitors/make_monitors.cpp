#include "monitors/make_monitors.hpp"

namespace mpsflume {

// Each defined in its own file of this directory.
std::unique_ptr<Monitor> make_gauge_monitor();
std::unique_ptr<Monitor> make_runup_monitor();
std::unique_ptr<Monitor> make_pressure_probe_monitor();
std::unique_ptr<Monitor> make_breaker_monitor();
std::unique_ptr<Monitor> make_overtopping_monitor();

MonitorList make_monitors() {
  MonitorList m;
  m.push_back(make_gauge_monitor());
  m.push_back(make_runup_monitor());
  m.push_back(make_pressure_probe_monitor());
  m.push_back(make_breaker_monitor());
  m.push_back(make_overtopping_monitor());
  return m;
}

}  // namespace mpsflume
