#pragma once
// The metric columns of every table that reports closed-loop runs (raisc
// simulate, a simulate stage's rows, its summary): one list of name with
// unit, meaning and field, so each metric is spelled once. The quarter
// layout's columns are the quarter car's; a half or full car's add its
// rotations and each corner's values (sim_result.hpp, docs/vehicle.md). The
// full car's list writes a run's metrics into a message between ranks,
// field by field.
#include <string>
#include <vector>

#include "core/model/car_params.hpp"
#include "core/parallel/bytes.hpp"
#include "core/scenario/sim_result.hpp"

namespace raisc {

struct MetricColumn {
  std::string name;  ///< column name, the unit as its suffix (_m_s2, _m, _N, _rad_s2; ratios bare)
  std::string doc;
  double Metrics::*field = nullptr;             ///< a field of the whole run, or
  double CornerMetrics::*corner_field = nullptr;  ///< a field of corner `corner`
  int corner = 0;

  double get(const Metrics& m) const { return field ? m.*field : m.corner[static_cast<std::size_t>(corner)].*corner_field; }
  double& ref(Metrics& m) const { return field ? m.*field : m.corner[static_cast<std::size_t>(corner)].*corner_field; }
};

/// The numeric metrics of layout l, in table order; `constraints_ok` follows them.
const std::vector<MetricColumn>& metric_columns(VehicleLayout l = VehicleLayout::quarter);
/// "rms_body_acc_m_s2,...,constraints_ok".
std::string metric_columns_header(VehicleLayout l = VehicleLayout::quarter);
/// The values of m (9 significant digits) and constraints_ok.
std::string metric_columns_row(const Metrics& m, VehicleLayout l = VehicleLayout::quarter);
/// The row of a run that produced no metrics: empty fields, constraints_ok false.
std::string metric_columns_blank(VehicleLayout l = VehicleLayout::quarter);
/// A run's status, message and metrics as message bytes (t_end and steps
/// are not sent): every metric of the full car's metric_columns() and
/// constraints_ok, field by field, so equal results give equal bytes.
void put_run_outcome(ByteWriter& w, const SimResult& r);
/// What put_run_outcome wrote (t_end and steps 0).
SimResult get_run_outcome(ByteReader& r);
/// The metrics a summary reports (mean and 95 % CI over replicates): a
/// half or full car's add its rotations and vibration total value.
const std::vector<std::string>& summary_metrics(VehicleLayout l = VehicleLayout::quarter);

}  // namespace raisc
