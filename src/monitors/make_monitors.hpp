#pragma once
// The run's monitors, in the one list of make_monitors.cpp.

#include "monitors/monitor.hpp"

namespace mpsflume {

// Every monitor the code has, in the order their keys appear in -help and they sample (each
// reads its own options afterwards; set-up then drops those with nothing to record).
MonitorList make_monitors();

}  // namespace mpsflume
