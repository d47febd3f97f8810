// The platform's shared services (statistics, tracer, frame table) for a
// test or benchmark that builds components itself.
#pragma once

#include "vp/bus/device.h"

namespace test {

struct ServiceSet {
  vp::Tracer tracer;
  vp::StatsRegistry stats;
  vp::FrameTable frames{tracer};
  vp::Services services{stats, tracer, frames};
};

}  // namespace test
