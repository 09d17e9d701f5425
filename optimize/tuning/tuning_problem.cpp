#include "optimize/tuning/tuning_problem.hpp"

#include <algorithm>

#include "core/config/config_error.hpp"
#include "core/parallel/bytes.hpp"
#include "core/random/rng.hpp"
#include "core/scenario/closed_loop.hpp"
#include "core/scenario/metric_columns.hpp"

namespace raisc {

std::uint64_t tuning_realisation_seed(std::uint64_t tune_seed, int k) {
  return derive_seed(tune_seed, "tune-realisation", static_cast<std::uint64_t>(k));
}
std::uint64_t held_out_realisation_seed(std::uint64_t tune_seed, int k) {
  return derive_seed(tune_seed, "held-out-realisation", static_cast<std::uint64_t>(k));
}

double realisation_mass_factor(std::uint64_t seed, double scatter) {
  if (scatter == 0.0) return 1.0;
  Rng rng(derive_seed(seed, "sprung-mass-scatter"));
  return 1.0 + scatter * rng.uniform(-1.0, 1.0);
}

Realisation realisation_of(ScenarioConfig cfg, std::uint64_t seed, double scatter) {
  cfg.simulation.seed = seed;
  if (scatter == 0.0) return {std::move(cfg), std::nullopt};
  const DesignModel nominal{cfg.vehicle, cfg.actuator};
  const double f = realisation_mass_factor(seed, scatter);
  if (cfg.vehicle.layout == VehicleLayout::quarter) {
    cfg.vehicle.sprung_mass *= f;
  } else {  // a half or full car: the body's mass and, as a load spread like the body, its inertias
    CarBody& b = cfg.vehicle.car.body(cfg.vehicle.layout);
    b.sprung_mass *= f, b.pitch_inertia *= f, b.roll_inertia *= f;
  }
  return {std::move(cfg), nominal};
}

ScenarioRun run_realisation(ScenarioConfig cfg, std::uint64_t seed, double scatter) {
  const Realisation r = realisation_of(std::move(cfg), seed, scatter);
  return run_scenario(r.cfg, nullptr, r.design);
}

namespace {
struct Objective {
  const char* name;
  double Metrics::*field;
};
constexpr Objective kObjectives[] = {{"rms_body_acc", &Metrics::rms_body_acc},
                                     {"rms_body_acc_wk", &Metrics::rms_body_acc_wk},
                                     {"vibration_total_value", &Metrics::vibration_total_value}};
}  // namespace

const std::vector<std::string>& tuning_objectives() {
  static const std::vector<std::string> v = [] {
    std::vector<std::string> n;
    for (const auto& o : kObjectives) n.emplace_back(o.name);
    return n;
  }();
  return v;
}

std::string tuning_objective_rule(const std::string& what, const std::string& name) {
  for (const auto& o : kObjectives)
    if (name == o.name) return {};
  return what + " " + shown_value(name) + ": must be one of " + joined(tuning_objectives());
}

double objective_value(const Metrics& m, const std::string& name) {
  for (const auto& o : kObjectives)
    if (name == o.name) return m.*o.field;
  throw ConfigError(tuning_objective_rule("tuning objective", name));
}

TuningProblem::TuningProblem(TuningScenario s) : s_(std::move(s)) {
  if (auto e = s_.base.validate(); !e.empty()) throw ConfigError(e);
  ranges_ = s_.base.controller.gain_ranges();
  if (ranges_.empty())
    throw ConfigError("controller.type = " + s_.base.controller.type + ": has no tuned gains");
  if (s_.seeds.empty()) throw ConfigError("tuning: needs at least one road realisation");
  if (!(s_.sprung_mass_scatter >= 0.0 && s_.sprung_mass_scatter <= 0.5))
    throw ConfigError("tuning: sprung_mass_scatter = " + std::to_string(s_.sprung_mass_scatter) + ": must lie in [0, 0.5]");
  if (auto e = tuning_objective_rule("tuning objective", s_.objective); !e.empty()) throw ConfigError(e);
  roads_.resize(s_.seeds.size());
}

std::shared_ptr<const RoadSignal> TuningProblem::road(std::size_t k) const {
  const std::lock_guard<std::mutex> lock(roads_mutex_);
  if (!roads_.at(k)) {
    ScenarioConfig cfg = s_.base;
    cfg.simulation.seed = s_.seeds[k];
    roads_[k] = scenario_road(cfg);
  }
  return roads_[k];
}

std::vector<double> TuningProblem::lower_bounds() const {
  std::vector<double> v;
  for (const auto& r : ranges_) v.push_back(r.lo);
  return v;
}
std::vector<double> TuningProblem::upper_bounds() const {
  std::vector<double> v;
  for (const auto& r : ranges_) v.push_back(r.hi);
  return v;
}
std::vector<std::string> TuningProblem::variable_names() const {
  std::vector<std::string> v;
  for (const auto& r : ranges_) v.push_back(r.key);
  return v;
}

ScenarioConfig TuningProblem::with_gains(const std::vector<double>& x) const {
  // Written into the design's typed parameters directly (no key lookup, no
  // YAML node per gain in the hot loop).
  ScenarioConfig cfg = s_.base;
  std::vector<double> g(ranges_.size());
  for (std::size_t i = 0; i < ranges_.size(); ++i) g[i] = std::clamp(x[i], ranges_[i].lo, ranges_[i].hi);
  cfg.controller.set_gains(g);
  return cfg;
}

namespace {
// A realisation's piece: whether the design could be built and run, then
// the run's status, message and metrics.
enum class PieceKind : std::uint8_t { config_error = 0, ran = 1 };

std::string ran_piece(const SimResult& r) {
  ByteWriter w;
  w.put(PieceKind::ran);
  put_run_outcome(w, r);
  return w.take();
}
std::string config_error_piece(const ConfigError& err) {
  return ByteWriter().put(PieceKind::config_error).put_text(err.what()).take();
}
}  // namespace

std::string TuningProblem::evaluate_piece(const std::vector<double>& x, std::size_t k) const {
  try {
    return ran_piece(run_realisation(with_gains(x), s_.seeds.at(k), s_.sprung_mass_scatter).result);
  } catch (const ConfigError& err) {
    return config_error_piece(err);
  }
}

std::size_t TuningProblem::piece_group() const { return s_.lanes ? static_cast<std::size_t>(lane_count()) : 1; }

std::vector<std::string> TuningProblem::evaluate_pieces(const std::vector<PieceRef>& refs) const {
  if (!s_.lanes) return Problem::evaluate_pieces(refs);
  std::vector<std::string> out(refs.size());
  std::vector<std::unique_ptr<PreparedRun>> runs;
  std::vector<std::size_t> slot;  // refs[slot[r]] is runs[r]
  for (std::size_t i = 0; i < refs.size(); ++i) {
    try {
      const Realisation r = realisation_of(with_gains(*refs[i].x), s_.seeds.at(refs[i].k), s_.sprung_mass_scatter);
      runs.push_back(prepare_run(r.cfg, r.design, road(refs[i].k)));
      slot.push_back(i);
    } catch (const ConfigError& err) {
      out[i] = config_error_piece(err);
    }
  }
  run_prepared(runs);
  for (std::size_t r = 0; r < runs.size(); ++r) out[slot[r]] = ran_piece(runs[r]->run.result);
  return out;
}

GainScore TuningProblem::score(const std::vector<double>& x) const {
  std::vector<std::string> pieces;
  for (std::size_t k = 0; k < s_.seeds.size(); ++k) pieces.push_back(evaluate_piece(x, k));
  return score_of(pieces);
}

GainScore TuningProblem::score_of(const std::vector<std::string>& pieces) const {
  GainScore out;
  Evaluation& e = out.evaluation;
  auto fail = [&](const std::string& why) {
    e.ok = false;
    e.status = why;
    e.objective = kFailedObjective;
    e.constraints.assign(3, kFailedViolation);
    return out;
  };
  const ConstraintLimits& l = s_.base.limits;
  double sum = 0.0;
  std::vector<double> g_stroke, g_force, g_sc;  // per realisation
  for (const std::string& piece : pieces) {
    ByteReader r(piece);
    if (r.get<PieceKind>() == PieceKind::config_error) return fail(r.get_text());
    const SimResult run = get_run_outcome(r);
    const SimStatus status = run.status;
    const std::string& message = run.message;
    const Metrics& m = run.metrics;
    out.runs.push_back(m);
    if (status != SimStatus::ok) return fail(message);
    sum += objective_value(m, s_.objective);
    g_stroke.push_back(m.max_abs_stroke / l.max_stroke - 1.0);
    g_force.push_back(m.max_abs_force / l.max_force - 1.0);
    g_sc.push_back(m.max_tire_load_ratio / l.max_tire_load_ratio - 1.0);
  }
  e.objective = sum / static_cast<double>(s_.seeds.size());
  e.constraints = {s_.aggregate.apply(g_stroke), s_.aggregate.apply(g_force), s_.aggregate.apply(g_sc)};
  return out;
}

}  // namespace raisc
