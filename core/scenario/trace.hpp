#pragma once
// Time series of a run, decimated (SimulationParams::trace_decimation): the
// quarter car's rows (TraceRow), or a half or full car's (CarTraceRow, the
// body's three modes and every corner's values, columns named with the
// corner as the metric columns are).
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "core/model/car_params.hpp"

namespace raisc {

struct TraceRow {
  double t, road, xb, vb, xw, vw, fa, stroke, body_acc, wheel_acc, command, tire_load_ratio;
  char road_class;
  int controller_mode;  ///< Controller::mode (RAISC: index of the gain set in use), -1 if none
};

/// A half or full car's row: t, then car_trace_columns(layout)'s values in
/// order, and the road class under corner 0.
struct CarTraceRow {
  double t = 0.0;
  std::vector<double> values;
  char road_class = '?';
};

/// The trace columns (raisc simulate --trace, a simulate stage's
/// STAGE_trace.csv after its case column): one header, one row writer.
/// true_class is the road's ISO class at that instant ('?' unlabelled);
/// controller_mode is Controller::mode (RAISC: the gain set in use).
std::string trace_csv_header();
std::string trace_csv_row(const TraceRow& r, int digits);
/// A half or full car's value columns (after t_s and true_class): heave,
/// pitch (and roll) with their rates and accelerations, then per corner its
/// road, wheel, force, stroke, body and wheel accelerations, command, S_c
/// and controller mode.
const std::vector<std::string>& car_trace_columns(VehicleLayout l);

struct Trace {
  VehicleLayout layout = VehicleLayout::quarter;
  std::vector<TraceRow> rows;         ///< the quarter car's
  std::vector<CarTraceRow> car_rows;  ///< a half or full car's

  void add(const TraceRow& r) { rows.push_back(r); }
  void add(CarTraceRow r) { car_rows.push_back(std::move(r)); }
  /// The header of this trace's rows (its layout's).
  std::string csv_header() const;
  /// Every row, each line prefixed by `prefix` (a stage's "case,"), `digits` significant.
  void write_rows(std::ostream& os, const std::string& prefix, int digits) const;
  /// The comfort signal over time: the quarter car's body acceleration, a
  /// half or full car's heave acceleration [m/s^2] (the PSD's input).
  std::vector<std::pair<double, double>> comfort() const;
  /// CSV with a header naming every column and its unit (10 digits).
  void write_csv(std::ostream& os) const;
};

}  // namespace raisc
