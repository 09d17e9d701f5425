#include "core/scenario/trace.hpp"

#include <iomanip>

namespace raisc {

void Trace::write_csv(std::ostream& os) const {
  os << "t_s,road_m,road_class,xb_m,vb_m_s,xw_m,vw_m_s,force_N,stroke_m,body_acc_m_s2,"
        "wheel_acc_m_s2,command_m,tire_load_ratio,controller_mode\n";
  os << std::setprecision(10);
  for (const auto& r : rows) {
    os << r.t << ',' << r.road << ',' << r.road_class << ',' << r.xb << ',' << r.vb << ',' << r.xw
       << ',' << r.vw << ',' << r.fa << ',' << r.stroke << ',' << r.body_acc << ',' << r.wheel_acc
       << ',' << r.command << ',' << r.tire_load_ratio << ',' << r.controller_mode << '\n';
  }
}

}  // namespace raisc
