#include "core/scenario/metric_columns.hpp"

#include <iterator>

#include "core/io/csv_row.hpp"

namespace raisc {

namespace {
constexpr MetricColumn kColumns[] = {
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
// Every double of Metrics is a column, and constraints_ok follows them (its
// padding after): a new field must be listed here, where the tables and
// the messages between ranks (put_run_outcome) read it.
static_assert(sizeof(Metrics) == (std::size(kColumns) + 1) * sizeof(double), "a Metrics field missing from kColumns");
}  // namespace

const std::vector<MetricColumn>& metric_columns() {
  static const std::vector<MetricColumn> v(std::begin(kColumns), std::end(kColumns));
  return v;
}

std::string metric_columns_header() {
  std::string h;
  for (const auto& c : metric_columns()) h += std::string(c.name) + ",";
  return h + "constraints_ok";
}

std::string metric_columns_row(const Metrics& m) {
  CsvRow r(9);
  for (const auto& c : metric_columns()) r << m.*c.field;
  r << m.constraints_ok;
  return r.str();
}

void put_run_outcome(ByteWriter& w, const SimResult& r) {
  w.put(r.status).put_text(r.message);
  for (const auto& c : metric_columns()) w.put<double>(r.metrics.*c.field);
  w.put<std::uint8_t>(r.metrics.constraints_ok);
}

SimResult get_run_outcome(ByteReader& r) {
  SimResult s;
  s.status = r.get<SimStatus>();
  s.message = r.get_text();
  for (const auto& c : metric_columns()) s.metrics.*c.field = r.get<double>();
  s.metrics.constraints_ok = r.get<std::uint8_t>() != 0;
  return s;
}

std::string metric_columns_blank() { return std::string(metric_columns().size(), ',') + "false"; }

const std::vector<std::string>& summary_metrics() {
  static const std::vector<std::string> v = {"rms_body_acc_m_s2", "rms_body_acc_wk_m_s2", "max_abs_stroke_m",
                                             "max_abs_force_N", "max_tire_load_ratio"};
  return v;
}

}  // namespace raisc
