#pragma once
// Time series of a run, decimated (SimulationParams::trace_decimation).
#include <ostream>
#include <vector>

namespace raisc {

struct TraceRow {
  double t, road, xb, vb, xw, vw, fa, stroke, body_acc, wheel_acc, command, tire_load_ratio;
  char road_class;
  int controller_mode;  ///< Controller::mode (RAISC: index of the gain set in use), -1 if none
};

struct Trace {
  std::vector<TraceRow> rows;
  /// CSV with a header naming every column and its unit.
  void write_csv(std::ostream& os) const;
};

}  // namespace raisc
