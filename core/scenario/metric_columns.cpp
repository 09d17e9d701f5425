#include "core/scenario/metric_columns.hpp"

#include <iterator>

#include "core/io/csv_row.hpp"

namespace raisc {

namespace {
struct Quarter {
  const char* name;
  const char* doc;
  double Metrics::*field;
};
constexpr Quarter kColumns[] = {
    {"rms_body_acc_m_s2", "RMS body acceleration (eq 43's measure)", &Metrics::rms_body_acc},
    {"rms_body_acc_wk_m_s2", "ISO 2631-1 Wk-weighted RMS body acceleration", &Metrics::rms_body_acc_wk},
    {"max_abs_stroke_m", "max |x_b - x_w| (limit 0.08 m)", &Metrics::max_abs_stroke},
    {"rms_stroke_m", "RMS suspension stroke", &Metrics::rms_stroke},
    {"max_abs_force_N", "max |F_a| (limit 1500 N)", &Metrics::max_abs_force},
    {"rms_force_N", "RMS actuator force", &Metrics::rms_force},
    {"max_tire_load_ratio", "max S_c, dynamic over static tyre load (limit 1)", &Metrics::max_tire_load_ratio},
    {"rms_tire_load_ratio", "RMS S_c", &Metrics::rms_tire_load_ratio},
    {"rms_wheel_acc_m_s2", "RMS wheel acceleration", &Metrics::rms_wheel_acc},
    {"max_abs_command_m", "max |U| applied", &Metrics::max_abs_command},
    {"command_saturation", "fraction of samples at the valve limit", &Metrics::command_saturation},
};
/// A corner's columns: the name's stem and unit suffix around the corner's name.
struct Corner {
  const char* stem;
  const char* unit;
  const char* doc;
  double CornerMetrics::*field;
};
constexpr Corner kCornerColumns[] = {
    {"rms_body_acc", "_m_s2", "RMS acceleration of the body over the corner", &CornerMetrics::rms_body_acc},
    {"max_abs_stroke", "_m", "max |stroke|", &CornerMetrics::max_abs_stroke},
    {"rms_stroke", "_m", "RMS stroke", &CornerMetrics::rms_stroke},
    {"max_abs_force", "_N", "max |F_a|", &CornerMetrics::max_abs_force},
    {"rms_force", "_N", "RMS actuator force", &CornerMetrics::rms_force},
    {"max_tire_load_ratio", "", "max S_c against the corner's own static load", &CornerMetrics::max_tire_load_ratio},
    {"rms_tire_load_ratio", "", "RMS S_c", &CornerMetrics::rms_tire_load_ratio},
    {"rms_wheel_acc", "_m_s2", "RMS wheel acceleration", &CornerMetrics::rms_wheel_acc},
};
// Every double of Metrics is a column, and constraints_ok follows the
// quarter car's (its padding after): a new field must be listed here, where
// the tables and the messages between ranks (put_run_outcome) read it.
static_assert(sizeof(Metrics) == (std::size(kColumns) + 1 + 6 + 4 * std::size(kCornerColumns)) * sizeof(double),
              "a Metrics field missing from kColumns");
static_assert(sizeof(CornerMetrics) == std::size(kCornerColumns) * sizeof(double), "a CornerMetrics field missing");

std::vector<MetricColumn> columns_of(VehicleLayout l) {
  std::vector<MetricColumn> v;
  for (const auto& c : kColumns) v.push_back({c.name, c.doc, c.field});
  if (l == VehicleLayout::quarter) return v;
  v.push_back({"rms_heave_acc_m_s2", "RMS heave acceleration at the CG", &Metrics::rms_heave_acc});
  v.push_back({"rms_pitch_acc_rad_s2", "RMS pitch acceleration", &Metrics::rms_pitch_acc});
  if (l == VehicleLayout::full) v.push_back({"rms_roll_acc_rad_s2", "RMS roll acceleration", &Metrics::rms_roll_acc});
  v.push_back({"rms_pitch_acc_we_rad_s2", "ISO 2631-1 We-weighted RMS pitch acceleration", &Metrics::rms_pitch_acc_we});
  if (l == VehicleLayout::full)
    v.push_back({"rms_roll_acc_we_rad_s2", "ISO 2631-1 We-weighted RMS roll acceleration", &Metrics::rms_roll_acc_we});
  v.push_back({"vibration_total_value_m_s2",
               "ISO 2631-1 vibration total value: Wk heave, We pitch x 0.40 m/rad and roll x 0.63 m/rad",
               &Metrics::vibration_total_value});
  for (int i = 0; i < corner_count(l); ++i)
    for (const auto& c : kCornerColumns)
      v.push_back({std::string(c.stem) + "_" + corner_name(l, i) + c.unit, std::string(c.doc) + " (" + corner_name(l, i) + ")",
                   nullptr, c.field, i});
  return v;
}
}  // namespace

const std::vector<MetricColumn>& metric_columns(VehicleLayout l) {
  static const std::vector<MetricColumn> v[3] = {columns_of(VehicleLayout::quarter), columns_of(VehicleLayout::half),
                                                 columns_of(VehicleLayout::full)};
  return v[static_cast<int>(l)];
}

std::string metric_columns_header(VehicleLayout l) {
  std::string h;
  for (const auto& c : metric_columns(l)) h += c.name + ",";
  return h + "constraints_ok";
}

std::string metric_columns_row(const Metrics& m, VehicleLayout l) {
  CsvRow r(9);
  for (const auto& c : metric_columns(l)) r << c.get(m);
  r << m.constraints_ok;
  return r.str();
}

void put_run_outcome(ByteWriter& w, const SimResult& r) {
  w.put(r.status).put_text(r.message);
  for (const auto& c : metric_columns(VehicleLayout::full)) w.put<double>(c.get(r.metrics));
  w.put<std::uint8_t>(r.metrics.constraints_ok);
}

SimResult get_run_outcome(ByteReader& r) {
  SimResult s;
  s.status = r.get<SimStatus>();
  s.message = r.get_text();
  for (const auto& c : metric_columns(VehicleLayout::full)) c.ref(s.metrics) = r.get<double>();
  s.metrics.constraints_ok = r.get<std::uint8_t>() != 0;
  return s;
}

std::string metric_columns_blank(VehicleLayout l) { return std::string(metric_columns(l).size(), ',') + "false"; }

const std::vector<std::string>& summary_metrics(VehicleLayout l) {
  // The quarter car's, and a car's rotations and vibration total value.
  auto of = [](VehicleLayout layout) {
    std::vector<std::string> v = {"rms_body_acc_m_s2", "rms_body_acc_wk_m_s2", "max_abs_stroke_m", "max_abs_force_N",
                                  "max_tire_load_ratio"};
    if (layout == VehicleLayout::quarter) return v;
    v.push_back("rms_pitch_acc_rad_s2");
    if (layout == VehicleLayout::full) v.push_back("rms_roll_acc_rad_s2");
    v.push_back("vibration_total_value_m_s2");
    return v;
  };
  static const std::vector<std::string> v[3] = {of(VehicleLayout::quarter), of(VehicleLayout::half),
                                                of(VehicleLayout::full)};
  return v[static_cast<int>(l)];
}

}  // namespace raisc
