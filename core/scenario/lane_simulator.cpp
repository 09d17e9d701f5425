#include "core/scenario/lane_simulator.hpp"

#include <array>
#include <cstring>
#include <map>
#include <memory>
#include <optional>

#include "core/config/config_error.hpp"
#include "core/control/hosm_nstsm.hpp"
#include "core/scenario/loop_parts.hpp"
#include "core/signal/wk_weighting.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

using simd::kLanes;
using simd::Vec;

int lane_count() { return kLanes; }

namespace {

/// A struct of T members, one lane per scalar struct: S<double> x kLanes -> S<Vec>.
template <template <class> class S>
S<Vec> gather(const std::array<const S<double>*, kLanes>& p) {
  constexpr std::size_t n = sizeof(S<double>) / sizeof(double);
  static_assert(sizeof(S<Vec>) == n * sizeof(Vec), "a struct of T members only");
  double tmp[n];
  Vec out[n];
  for (int l = 0; l < kLanes; ++l) {
    std::memcpy(tmp, p[l], sizeof tmp);
    for (std::size_t j = 0; j < n; ++j) out[j][l] = tmp[j];
  }
  S<Vec> r;
  std::memcpy(&r, out, sizeof r);
  return r;
}

/// Lane l of a struct of T members: S<Vec> -> S<double> (gather's inverse).
template <template <class> class S>
S<double> lane_of(const S<Vec>& v, int l) {
  constexpr std::size_t n = sizeof(S<double>) / sizeof(double);
  static_assert(sizeof(S<Vec>) == n * sizeof(Vec), "a struct of T members only");
  Vec in[n];
  double tmp[n];
  std::memcpy(in, &v, sizeof in);
  for (std::size_t j = 0; j < n; ++j) tmp[j] = in[j][l];
  S<double> r;
  std::memcpy(&r, tmp, sizeof r);
  return r;
}

/// One group of up to kLanes setups (lanes past `count` repeat lane 0 and
/// start dead).
struct Group {
  std::array<const SimulationSetup*, kLanes> su{};
  int count = 0;
};

/// Whether HOSM-NSTSM's law runs in lanes: every lane a hosm controller.
std::array<const HosmNstsmController*, kLanes> hosm_lanes(const Group& g) {
  std::array<const HosmNstsmController*, kLanes> h{};
  for (int l = 0; l < kLanes; ++l) {
    h[l] = dynamic_cast<const HosmNstsmController*>(g.su[l]->controller);
    if (!h[l]) return {};
  }
  return h;
}

/// Whether every lane's controller reads the true state (the ideal,
/// noiseless suite): then the measurement is the lanes' state itself.
bool true_state(const Group& g) {
  for (int l = 0; l < kLanes; ++l)
    if (!g.su[l]->sensors.ideal() || !g.su[l]->sensor.noiseless()) return false;
  return true;
}

template <bool kActuator>
void run_group(const Group& g, std::vector<SimResult>& out, const std::vector<std::size_t>& index) {
  const SimulationSetup& first = *g.su[0];
  const SimulationParams& sp = first.sim;
  const long nsteps = sp.steps();
  const long every = sp.control_every();
  const double h = sp.dt;
  const long settle_step = std::lround(std::ceil(sp.settle_time / h - 1e-9));

  // The road of each lane on the RK4 stage grid, one table per distinct road.
  std::map<const RoadSignal*, std::vector<double>> tables;
  std::array<const double*, kLanes> xf_tab{};
  for (int l = 0; l < kLanes; ++l) {
    auto [it, fresh] = tables.try_emplace(g.su[l]->road);
    if (fresh) {
      const RoadSampler xf(*g.su[l]->road, 0.5 * h);
      it->second.resize(static_cast<std::size_t>(2 * nsteps + 3));
      for (long k = 0; k < 2 * nsteps + 3; ++k) it->second[static_cast<std::size_t>(k)] = xf(k);
    }
    xf_tab[l] = it->second.data();
  }
  // Lanes on one road realisation (particles of a swarm) read it once.
  const bool one_road = tables.size() == 1;
  auto road = [&](long k) {
    if (one_road) return simd::broadcast(xf_tab[0][k], Vec{});
    Vec v;
    for (int l = 0; l < kLanes; ++l) v[l] = xf_tab[l][k];
    return v;
  };

  std::array<const PlantCoeffs<double>*, kLanes> pc{};
  Vec umax{};
  for (int l = 0; l < kLanes; ++l) {
    pc[l] = &g.su[l]->plant->coeffs();
    umax[l] = g.su[l]->plant->actuator().max_valve_opening;
  }
  const PlantCoeffs<Vec> c = gather<PlantCoeffs>(pc);

  // The controller: HOSM-NSTSM's law in lanes, or each lane's scalar sample.
  const auto hosm = hosm_lanes(g);
  const bool vector_law = kActuator && hosm[0] != nullptr;
  std::optional<HosmCoeffs<Vec>> hc;
  if (vector_law) {
    std::array<const HosmCoeffs<double>*, kLanes> p{};
    for (int l = 0; l < kLanes; ++l) p[l] = &hosm[l]->coeffs();
    hc = gather<HosmCoeffs>(p);
  }
  Vec i1{}, i2{};  // the law's integrals (vector_law)
  std::vector<std::unique_ptr<ControlSample>> sample(kLanes);
  std::array<ControllerState, kLanes> cs{};
  // Sensors and estimators stay scalar, one per lane (their own state and
  // noise streams); with the vector law only the measurement crosses over.
  const bool measured_lanes = kActuator && !(vector_law && true_state(g));
  for (int l = 0; l < kLanes; ++l) {
    g.su[l]->controller->reset(cs[l]);
    if (measured_lanes) sample[l] = std::make_unique<ControlSample>(*g.su[l]);
  }

  PlantStateT<Vec> s;
  {
    const Vec x0 = road(0);
    Vec init{};
    for (int l = 0; l < kLanes; ++l) init[l] = g.su[l]->sim.initial_stroke;
    s.xb = x0 + init;
    s.xw = x0;
  }
  const WkFilter wk(1.0 / h);
  const auto& sections = wk.sections();
  Vec z1[4] = {}, z2[4] = {};
  RunAccumulator<Vec> acc;
  Vec u{}, max_u{}, saturated{};
  long samples = 0;
  std::array<bool, kLanes> live{};
  int live_count = 0;
  for (int l = 0; l < g.count; ++l) live[l] = true, ++live_count;

  auto finish = [&](int l, SimStatus status, std::string message, double t_end, long steps) {
    SimResult r;
    r.status = status;
    r.message = std::move(message);
    r.t_end = t_end;
    r.steps = steps;
    r.metrics = finish_metrics(lane_of<RunAccumulator>(acc, l), max_u[l], samples ? saturated[l] / samples : 0.0,
                               g.su[l]->limits, status == SimStatus::ok);
    out[index[l]] = std::move(r);
    live[l] = false;
    --live_count;
    // Masked from here on: a benign state, its sums never read again.
    s.xb[l] = s.vb[l] = s.xw[l] = s.vw[l] = s.fa[l] = 0.0;
    u[l] = i1[l] = i2[l] = 0.0;
  };

  auto record = [&](long n, Vec xfn) {
    const Vec ab = plant_body_acc(c, s);
    Vec wab = ab;
    for (int i = 0; i < 4; ++i) wab = sections[static_cast<std::size_t>(i)].step(wab, z1[i], z2[i]);
    if (n >= settle_step) {
      const Vec d = s.stroke();
      const Vec tlr = plant_tire_load_ratio(c, s, xfn);
      acc.add(ab, wab, d, s.fa, tlr, plant_wheel_acc(c, s, xfn));
    }
  };

  long control_in = 0;  // steps to the next controller sample (no integer division per step)
  for (long n = 0; n < nsteps && live_count > 0; ++n) {
    const double t = h * static_cast<double>(n);
    const Vec xf0 = road(2 * n);
    if (control_in-- == 0) {
      control_in = every - 1;
      if constexpr (kActuator) {
        Vec raw;
        if (vector_law) {
          Vec stroke = s.xb - s.xw, rate = s.vb - s.vw, force = s.fa, tire = s.xw - xf0;
          if (measured_lanes)
            for (int l = 0; l < kLanes; ++l)
              if (live[l]) {
                const Measurement m = sample[l]->measure(lane_of<PlantStateT>(s, l), xf0[l], t);
                stroke[l] = m.stroke, rate[l] = m.stroke_rate, force[l] = m.force, tire[l] = m.tire_deflection;
              }
          const HosmTermsT<Vec> terms = hosm_terms(*hc, stroke, rate, force, tire, i1, i2);
          hosm_integrate(*hc, terms, sp.control_period, i1, i2);
          raw = terms.u;
        } else {
          raw = Vec{};
          for (int l = 0; l < kLanes; ++l)
            if (live[l]) raw[l] = sample[l]->command(lane_of<PlantStateT>(s, l), xf0[l], t, cs[l]);
        }
        const auto ok = simd::finite(raw);
        if (simd::any(~ok)) {
          for (int l = 0; l < kLanes; ++l)
            if (live[l] && !ok[l]) finish(l, SimStatus::diverged, nonfinite_command_message(t, *g.su[l]->controller), t, n);
          raw = ok ? raw : Vec{};
        }
        // std::clamp(raw, -umax, umax): (v < lo) ? lo : (hi < v) ? hi : v
        u = raw < -umax ? -umax : (umax < raw ? umax : raw);
        if (measured_lanes)
          for (int l = 0; l < kLanes; ++l)
            if (live[l]) sample[l]->applied(u[l]);
        ++samples;
        saturated = simd::abs(u) >= umax ? saturated + 1.0 : saturated;
        max_u = simd::max(max_u, simd::abs(u));
      }
    }
    record(n, xf0);
    plant_rk4_step<kActuator>(c, s, xf0, road(2 * n + 1), road(2 * n + 2), u, h);
    const auto bad = plant_diverged(s);
    if (simd::any(bad)) {
      const double t1 = h * static_cast<double>(n + 1);
      const auto finite = plant_finite(s);
      for (int l = 0; l < kLanes; ++l)
        if (live[l] && bad[l])
          finish(l, SimStatus::diverged, plant_divergence_message(t1, finite[l] != 0, *g.su[l]->controller, h), t1,
                 n + 1);
    }
  }
  if (live_count == 0) return;
  record(nsteps, road(2 * nsteps));
  for (int l = 0; l < kLanes; ++l)
    if (live[l]) finish(l, SimStatus::ok, {}, h * static_cast<double>(nsteps), nsteps);
}

}  // namespace

bool lane_compatible(const SimulationSetup& a, const SimulationSetup& b) {
  return !a.on_step && !b.on_step && a.controller->uses_actuator() == b.controller->uses_actuator() &&
         a.sim.dt == b.sim.dt && a.sim.steps() == b.sim.steps() && a.sim.control_period == b.sim.control_period &&
         a.sim.settle_time == b.sim.settle_time;
}

std::vector<SimResult> simulate_lanes(const std::vector<SimulationSetup>& setups) {
  for (const auto& su : setups) check_setup(su);
  std::vector<SimResult> out(setups.size());
  std::vector<bool> done(setups.size(), false);
  for (std::size_t i = 0; i < setups.size(); ++i) {
    if (done[i]) continue;
    if (setups[i].on_step) {  // observers see one run's steps: the scalar path
      out[i] = simulate(setups[i]);
      done[i] = true;
      continue;
    }
    // The next kLanes compatible setups from i on, in order.
    Group g;
    std::vector<std::size_t> index;
    for (std::size_t j = i; j < setups.size() && g.count < kLanes; ++j)
      if (!done[j] && lane_compatible(setups[i], setups[j])) {
        g.su[static_cast<std::size_t>(g.count++)] = &setups[j];
        index.push_back(j);
        done[j] = true;
      }
    for (int l = g.count; l < kLanes; ++l) g.su[static_cast<std::size_t>(l)] = g.su[0], index.push_back(index[0]);
    if (setups[i].controller->uses_actuator()) run_group<true>(g, out, index);
    else run_group<false>(g, out, index);
  }
  return out;
}

}  // namespace raisc
