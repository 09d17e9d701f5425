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

void Trace::write_csv(std::ostream& os) const {
  os << trace_csv_header() << '\n';
  for (const auto& r : rows) os << trace_csv_row(r, 10) << '\n';
}

}  // namespace raisc
