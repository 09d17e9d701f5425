#pragma once
// Time series of a run, decimated (SimulationParams::trace_decimation).
#include <ostream>
#include <string>
#include <vector>

namespace raisc {

struct TraceRow {
  double t, road, xb, vb, xw, vw, fa, stroke, body_acc, wheel_acc, command, tire_load_ratio;
  char road_class;
  int controller_mode;  ///< Controller::mode (RAISC: index of the gain set in use), -1 if none
};

/// The trace columns (raisc simulate --trace, a simulate stage's
/// STAGE_trace.csv after its case column): one header, one row writer.
/// true_class is the road's ISO class at that instant ('?' unlabelled);
/// controller_mode is Controller::mode (RAISC: the gain set in use).
std::string trace_csv_header();
std::string trace_csv_row(const TraceRow& r, int digits);

struct Trace {
  std::vector<TraceRow> rows;
  /// CSV with a header naming every column and its unit (10 digits).
  void write_csv(std::ostream& os) const;
};

}  // namespace raisc
