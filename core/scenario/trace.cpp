#include "core/scenario/trace.hpp"

#include "core/io/csv_row.hpp"

namespace raisc {

std::string trace_csv_header() {
  return "t_s,road_m,true_class,xb_m,vb_m_s,xw_m,vw_m_s,force_N,stroke_m,body_acc_m_s2,"
         "wheel_acc_m_s2,command_m,tire_load_ratio,controller_mode";
}

std::string trace_csv_row(const TraceRow& r, int digits) {
  CsvRow row(digits);
  row << r.t << r.road << std::string(1, r.road_class) << r.xb << r.vb << r.xw << r.vw << r.fa << r.stroke << r.body_acc
      << r.wheel_acc << r.command << r.tire_load_ratio << r.controller_mode;
  return row.str();
}

namespace {
std::vector<std::string> car_columns(VehicleLayout l) {
  std::vector<std::string> v = {"heave_m", "heave_rate_m_s", "pitch_rad", "pitch_rate_rad_s"};
  if (l == VehicleLayout::full) v.insert(v.end(), {"roll_rad", "roll_rate_rad_s"});
  v.insert(v.end(), {"heave_acc_m_s2", "pitch_acc_rad_s2"});
  if (l == VehicleLayout::full) v.push_back("roll_acc_rad_s2");
  for (int i = 0; i < corner_count(l); ++i) {
    const std::string c = corner_name(l, i);
    for (const auto& [stem, unit] : {std::pair{"road", "_m"}, std::pair{"xw", "_m"}, std::pair{"vw", "_m_s"},
                                     std::pair{"force", "_N"}, std::pair{"stroke", "_m"}, std::pair{"body_acc", "_m_s2"},
                                     std::pair{"wheel_acc", "_m_s2"}, std::pair{"command", "_m"},
                                     std::pair{"tire_load_ratio", ""}, std::pair{"controller_mode", ""}})
      v.push_back(std::string(stem) + "_" + c + unit);
  }
  return v;
}
}  // namespace

const std::vector<std::string>& car_trace_columns(VehicleLayout l) {
  static const std::vector<std::string> v[3] = {{}, car_columns(VehicleLayout::half), car_columns(VehicleLayout::full)};
  return v[static_cast<int>(l)];
}

std::string Trace::csv_header() const {
  if (layout == VehicleLayout::quarter) return trace_csv_header();
  std::string h = "t_s,true_class";
  for (const auto& c : car_trace_columns(layout)) h += "," + c;
  return h;
}

void Trace::write_rows(std::ostream& os, const std::string& prefix, int digits) const {
  if (layout == VehicleLayout::quarter) {
    for (const auto& r : rows) os << prefix << trace_csv_row(r, digits) << '\n';
    return;
  }
  for (const auto& r : car_rows) {
    CsvRow row(digits);
    row << r.t << std::string(1, r.road_class);
    for (double x : r.values) row << x;
    os << prefix << row.str() << '\n';
  }
}

std::vector<std::pair<double, double>> Trace::comfort() const {
  std::vector<std::pair<double, double>> out;
  if (layout == VehicleLayout::quarter) {
    for (const auto& r : rows) out.emplace_back(r.t, r.body_acc);
    return out;
  }
  const auto& cols = car_trace_columns(layout);
  std::size_t heave_acc = 0;
  while (cols[heave_acc] != "heave_acc_m_s2") ++heave_acc;
  for (const auto& r : car_rows) out.emplace_back(r.t, r.values[heave_acc]);
  return out;
}

void Trace::write_csv(std::ostream& os) const {
  os << csv_header() << '\n';
  write_rows(os, "", 10);
}

}  // namespace raisc
