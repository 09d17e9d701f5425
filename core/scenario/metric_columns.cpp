#include "core/scenario/metric_columns.hpp"

#include "core/io/csv_row.hpp"

namespace raisc {

const std::vector<MetricColumn>& metric_columns() {
  static const std::vector<MetricColumn> v = {
      {"rms_body_acc_m_s2", "RMS body acceleration (eq 43's measure)", [](const Metrics& m) { return m.rms_body_acc; }},
      {"rms_body_acc_wk_m_s2", "ISO 2631-1 Wk-weighted RMS body acceleration", [](const Metrics& m) { return m.rms_body_acc_wk; }},
      {"max_abs_stroke_m", "max |x_b - x_w| (limit 0.08 m)", [](const Metrics& m) { return m.max_abs_stroke; }},
      {"rms_stroke_m", "RMS suspension stroke", [](const Metrics& m) { return m.rms_stroke; }},
      {"max_abs_force_N", "max |F_a| (limit 1500 N)", [](const Metrics& m) { return m.max_abs_force; }},
      {"rms_force_N", "RMS actuator force", [](const Metrics& m) { return m.rms_force; }},
      {"max_tire_load_ratio", "max S_c, dynamic over static tyre load (limit 1)", [](const Metrics& m) { return m.max_tire_load_ratio; }},
      {"rms_tire_load_ratio", "RMS S_c", [](const Metrics& m) { return m.rms_tire_load_ratio; }},
      {"rms_wheel_acc_m_s2", "RMS wheel acceleration", [](const Metrics& m) { return m.rms_wheel_acc; }},
      {"max_abs_command_m", "max |U| applied", [](const Metrics& m) { return m.max_abs_command; }},
      {"command_saturation", "fraction of samples at the valve limit", [](const Metrics& m) { return m.command_saturation; }},
  };
  return v;
}

std::string metric_columns_header() {
  std::string h;
  for (const auto& c : metric_columns()) h += std::string(c.name) + ",";
  return h + "constraints_ok";
}

std::string metric_columns_row(const Metrics& m) {
  CsvRow r(9);
  for (const auto& c : metric_columns()) r << c.get(m);
  r << m.constraints_ok;
  return r.str();
}

std::string metric_columns_blank() { return std::string(metric_columns().size(), ',') + "false"; }

const std::vector<std::string>& summary_metrics() {
  static const std::vector<std::string> v = {"rms_body_acc_m_s2", "rms_body_acc_wk_m_s2", "max_abs_stroke_m",
                                             "max_abs_force_N", "max_tire_load_ratio"};
  return v;
}

}  // namespace raisc
