#include "optimize/fitting/actuator_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <ceres/ceres.h>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "core/config/config_error.hpp"
#include "core/config/work_limits.hpp"

namespace raisc {

const char* to_string(FitStatus s) {
  switch (s) {
    case FitStatus::ok: return "ok";
    case FitStatus::partly_identified: return "partly_identified";
    case FitStatus::not_identifiable: return "not_identifiable";
    case FitStatus::no_convergence: return "no_convergence";
    case FitStatus::model_mismatch: return "model_mismatch";
  }
  return "unknown";
}

bool usable(FitStatus s) { return s == FitStatus::ok || s == FitStatus::partly_identified; }

double fitted_value(const ActuatorParams& a, const std::string& name) {
  if (name == "alpha") return a.alpha;
  if (name == "C_tp") return a.leakage;
  if (name == "Cd_w") return a.orifice_coefficient();
  throw ConfigError("'" + name + "': not a fitted actuator parameter (alpha, C_tp, Cd_w)");
}

void set_fitted_value(ActuatorParams& a, const std::string& name, double value) {
  if (name == "alpha") a.alpha = value;
  else if (name == "C_tp") a.leakage = value;
  else if (name == "Cd_w") a.valve_width = value / a.discharge_coefficient;
  else throw ConfigError("'" + name + "': not a fitted actuator parameter (alpha, C_tp, Cd_w)");
}

ActuatorParams scaled_start(const ActuatorParams& a, double factor) {
  ActuatorParams s = a;
  s.alpha *= factor;
  s.leakage /= factor;
  s.valve_width *= factor;
  return s;
}

std::string ActuatorFitOptions::validate() const {
  if (fit.empty()) return "--fit: name at least one of alpha, C_tp, Cd_w";
  for (const auto& f : fit)
    if (f != "alpha" && f != "C_tp" && f != "Cd_w")
      return "--fit " + f + ": not a fitted parameter (alpha, C_tp, Cd_w)";
  if (auto e = initial.validate(); !e.empty()) return e;
  if (!(huber_scale >= 0 && std::isfinite(huber_scale))) return "--loss huber:SCALE: scale must be > 0";
  if (max_iterations < 1 || max_iterations > 100000) return "max_iterations: must lie in [1, 100000]";
  if (segments < 1 || segments > 10000) return "--segments (segments) = " + std::to_string(segments) + ": must lie in [1, 10000]";
  if (!(std::isfinite(max_step) && max_step >= 1e-7 && max_step <= 1.0))
    return "--max-step (max_step): must lie in [1e-7, 1] s";
  if (!(std::isfinite(continuity_weight) && continuity_weight > 0)) return "continuity_weight: must be > 0";
  if (!(std::isfinite(weak_threshold) && weak_threshold > 0)) return "--weak-threshold (weak_threshold): must be > 0";
  return {};
}

namespace {

/// One shooting segment: samples first..last simulated from the segment's
/// own initial force; residuals for first..last-1 (first..last for the final
/// segment), then the continuity residual to the next segment's start.
struct SegmentResidual {
  const ActuatorInputGrid* grid;
  const std::vector<double>* f;
  const std::vector<double>* weights;
  ActuatorParams fixed;
  int idx_alpha = -1, idx_ctp = -1, idx_cdw = -1;
  double scale = 1.0, continuity = 1.0;
  std::size_t first = 0, last = 0;
  bool has_next = false;

  std::size_t samples() const { return has_next ? last - first : last - first + 1; }

  template <class T>
  ActuatorForceParams<T> params_of(const T* lp) const {
    using std::exp;
    return {idx_alpha >= 0 ? exp(lp[idx_alpha]) : T(fixed.alpha), idx_ctp >= 0 ? exp(lp[idx_ctp]) : T(fixed.leakage),
            idx_cdw >= 0 ? exp(lp[idx_cdw]) : T(fixed.orifice_coefficient()), fixed.supply_pressure,
            fixed.piston_area, fixed.fluid_density};
  }

  template <class T>
  bool operator()(T const* const* params, T* residuals) const {
    std::vector<T> sim(last - first + 1);
    simulate_actuator_force(params_of(params[0]), *grid, first, last, params[1][0], sim.data());
    // A trial step whose force leaves the finite numbers is refused (Ceres
    // then shrinks the step), not handed on as NaN.
    using ceres::isfinite;
    using std::isfinite;
    for (const T& x : sim)
      if (!isfinite(x)) return false;
    const std::size_t m = samples();
    for (std::size_t j = 0; j < m; ++j)
      residuals[j] = T((*weights)[first + j] / scale) * (T((*f)[first + j]) - sim[j]);
    if (has_next) residuals[m] = T(continuity / scale) * (sim[last - first] - params[2][0]);
    return true;
  }
};

std::string direction_text(const Eigen::VectorXd& v, const std::vector<std::string>& names) {
  std::ostringstream os;
  os << std::setprecision(2) << std::fixed;
  bool first = true;
  // Sign convention: the largest loading positive.
  Eigen::Index big = 0;
  v.cwiseAbs().maxCoeff(&big);
  const double sgn = v(big) < 0 ? -1.0 : 1.0;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double x = sgn * v(i);
    if (std::abs(x) < 0.005) continue;
    if (first) os << (x < 0 ? "-" : "") << std::abs(x) << " log " << names[static_cast<std::size_t>(i)];
    else os << (x < 0 ? " - " : " + ") << std::abs(x) << " log " << names[static_cast<std::size_t>(i)];
    first = false;
  }
  return os.str();
}

}  // namespace

ActuatorFitResult fit_actuator(const BenchRecord& r, const ActuatorFitOptions& o) {
  if (auto e = o.validate(); !e.empty()) throw ConfigError(e);
  // A force that never moves carries nothing to fit (a disconnected load
  // cell); the solver searched it for minutes before this rule.
  if (!r.f.empty() && std::all_of(r.f.begin(), r.f.end(), [&](double f) { return f == r.f.front(); })) {
    std::ostringstream os;
    os << "the record's force is " << r.f.front() << " N at every one of its " << r.f.size()
       << " samples: nothing was measured (a disconnected load cell?), there is nothing to fit";
    throw ConfigError(os.str());
  }
  const std::size_t n = r.t.size(), k = o.fit.size();
  if (n < kMinBenchSamples)
    throw ConfigError("fit-actuator: the record has " + std::to_string(n) + " samples, needs at least " +
                      std::to_string(kMinBenchSamples));
  const std::size_t S = static_cast<std::size_t>(o.segments);
  if (S * 20 > n)
    throw ConfigError("--segments (segments) = " + std::to_string(S) + ": the record's " + std::to_string(n) +
                      " samples allow at most " + std::to_string(n / 20) + " (20 samples per segment)");
  ActuatorFitResult res;
  res.fitted = o.initial;
  for (std::size_t i = 0; i < k; ++i)
    res.parameters.push_back({o.fit[i], 0.0, 0.0, false, fitted_value(o.initial, o.fit[i]), false});

  // The record's sub-step grid: sub-steps of max_step, also short enough for
  // the valve term's stiffness at 1.5 x the current alpha Cd_w; rebuilt (and
  // the fit re-solved on it) when the fit leaves [1/4, 1] of what the grid
  // was built for, so the final grid resolves the fitted actuator, whatever
  // the start.
  ActuatorInputGrid grid;
  double grid_stiffness = 0;  // alpha Cd_w [N m^-4] the grid resolves
  auto build_grid = [&](double alpha, double cd_w, double leak) {
    ActuatorForceParams<double> q{alpha, leak, cd_w, o.initial.supply_pressure, o.initial.piston_area, o.initial.fluid_density};
    grid = make_actuator_input_grid(r.t, r.u, r.v, o.max_step, 1.5 * actuator_stiffness_per_m(q), 1.5 * alpha * leak,
                                    kMaxFitSubsteps);
    grid_stiffness = 1.5 * alpha * cd_w;
  };
  try {
    build_grid(o.initial.alpha, o.initial.orifice_coefficient(), o.initial.leakage);
  } catch (const std::length_error& e) {
    res.status = FitStatus::not_identifiable;
    res.message = std::string(e.what()) + " (valve openings this large make the force equation too stiff to fit)";
    return res;
  }

  std::vector<double> weights(n, 1.0);
  double mean = 0, var = 0;
  for (double f : r.f) mean += f;
  mean /= static_cast<double>(n);
  for (double f : r.f) var += (f - mean) * (f - mean);
  var /= static_cast<double>(n);
  const double scale = std::max(std::sqrt(var), 1e-9);

  std::vector<double> logp(k);
  for (std::size_t i = 0; i < k; ++i) logp[i] = std::log(res.parameters[i].initial);
  std::vector<std::size_t> bounds(S + 1);
  for (std::size_t s = 0; s <= S; ++s) bounds[s] = (s * (n - 1)) / S;
  std::vector<double> f0(S);
  for (std::size_t s = 0; s < S; ++s) f0[s] = r.f[bounds[s]];  // each segment starts at the measured force

  int idx_alpha = -1, idx_ctp = -1, idx_cdw = -1;  // where each fitted parameter sits in logp
  for (std::size_t i = 0; i < k; ++i) {
    if (o.fit[i] == "alpha") idx_alpha = static_cast<int>(i);
    if (o.fit[i] == "C_tp") idx_ctp = static_cast<int>(i);
    if (o.fit[i] == "Cd_w") idx_cdw = static_cast<int>(i);
  }
  ceres::Problem problem;
  std::vector<ceres::ResidualBlockId> blocks;
  std::vector<long> row_sample;  // the sample of each residual row, -1 for a continuity row
  for (std::size_t s = 0; s < S; ++s) {
    SegmentResidual seg;
    seg.grid = &grid;
    seg.f = &r.f;
    seg.weights = &weights;
    seg.fixed = o.initial;
    seg.idx_alpha = idx_alpha;
    seg.idx_ctp = idx_ctp;
    seg.idx_cdw = idx_cdw;
    seg.scale = scale;
    seg.continuity = o.continuity_weight;
    seg.first = bounds[s];
    seg.last = bounds[s + 1];
    seg.has_next = s + 1 < S;
    const std::size_t m = seg.samples();
    for (std::size_t j = 0; j < m; ++j) row_sample.push_back(static_cast<long>(seg.first + j));
    if (seg.has_next) row_sample.push_back(-1);
    auto* cost = new ceres::DynamicAutoDiffCostFunction<SegmentResidual, 4>(new SegmentResidual(seg));
    cost->AddParameterBlock(static_cast<int>(k));
    cost->AddParameterBlock(1);
    if (seg.has_next) cost->AddParameterBlock(1);
    cost->SetNumResiduals(static_cast<int>(m + (seg.has_next ? 1 : 0)));
    std::vector<double*> pb = {logp.data(), &f0[s]};
    if (seg.has_next) pb.push_back(&f0[s + 1]);
    blocks.push_back(problem.AddResidualBlock(cost, nullptr, pb));
  }
  ceres::Problem::EvaluateOptions eo;
  eo.residual_blocks = blocks;
  eo.parameter_blocks.push_back(logp.data());
  for (auto& x : f0) eo.parameter_blocks.push_back(&x);
  const std::size_t rows = row_sample.size(), cols = k + S;

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  so.function_tolerance = 1e-14;
  so.parameter_tolerance = 1e-14;
  so.gradient_tolerance = 1e-16;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  // The model on this record: false when it cannot be evaluated (a force
  // that leaves the finite numbers), never a read of an empty result.
  auto evaluate = [&](double* c, std::vector<double>* resid, ceres::CRSMatrix* jac) {
    if (!problem.Evaluate(eo, c, resid, nullptr, jac) || !std::isfinite(*c)) return false;
    if (resid && resid->size() != rows) return false;
    if (jac && (jac->num_rows != static_cast<int>(rows) || jac->num_cols != static_cast<int>(cols))) return false;
    return true;
  };
  auto unusable = [&](const std::string& where) {
    std::ostringstream os;
    os << "the actuator model cannot be evaluated on this record (" << where << ": the simulated force is not finite)";
    res.status = FitStatus::not_identifiable;
    res.message = os.str();
    return res;
  };
  // Unweighted residuals [N] at the current point, by sample, and (when
  // asked) each segment's end force minus the next one's start [N], from the
  // continuity rows.
  auto force_residuals = [&](std::vector<double>& by_sample, std::vector<double>* gaps = nullptr) {
    const std::vector<double> w_save = weights;
    std::fill(weights.begin(), weights.end(), 1.0);
    std::vector<double> resid;
    double c;
    const bool ok = evaluate(&c, &resid, nullptr);
    weights = w_save;
    if (!ok) return false;
    by_sample.assign(n, 0.0);
    if (gaps) gaps->clear();
    for (std::size_t q = 0; q < rows; ++q)
      if (row_sample[q] >= 0) by_sample[static_cast<std::size_t>(row_sample[q])] = resid[q] * scale;
      else if (gaps) gaps->push_back(resid[q] * scale / o.continuity_weight);
    return true;
  };
  {
    double c0;
    if (!evaluate(&c0, nullptr, nullptr)) return unusable("at the initial parameters");
  }
  // Huber by IRLS: solve, reweight from the residuals, until the weights settle.
  const int outer = o.huber_scale > 0 ? 30 : 1;
  std::vector<double> by_sample;
  auto current = [&](const std::string& name) {
    for (std::size_t i = 0; i < k; ++i)
      if (o.fit[i] == name) return std::exp(logp[i]);
    return fitted_value(o.initial, name);
  };
  for (int it = 0; it < outer + 5; ++it) {
    ceres::Solve(so, &problem, &summary);
    res.iterations += static_cast<int>(summary.iterations.size());
    const double stiff = current("alpha") * current("Cd_w");
    if (stiff > grid_stiffness / 1.5 || stiff < grid_stiffness / 6.0) {
      try {
        build_grid(current("alpha"), current("Cd_w"), current("C_tp"));
      } catch (const std::length_error& e) {
        res.status = FitStatus::not_identifiable;
        res.message = std::string(e.what()) + " (at the fitted parameters)";
        return res;
      }
      ++res.grid_rebuilds;
      if (res.grid_rebuilds <= 5) continue;  // re-solve on the grid for the fitted actuator
    }
    if (o.huber_scale <= 0) break;
    if (!force_residuals(by_sample)) return unusable("during the robust reweighting");
    double change = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double rn = std::abs(by_sample[i]);
      const double w = rn <= o.huber_scale ? 1.0 : std::sqrt(o.huber_scale / rn);
      change = std::max(change, std::abs(w - weights[i]));
      weights[i] = w;
    }
    if (change < 1e-6) break;
  }
  res.substeps = grid.steps.size();
  res.valve_zero_crossings = grid.valve_zero_crossings;
  res.termination = ceres::TerminationTypeToString(summary.termination_type);
  res.final_cost = summary.final_cost;
  res.initial_force = f0[0];
  res.segment_forces = f0;
  for (std::size_t i = 0; i < k; ++i) {
    res.parameters[i].value = std::exp(logp[i]);
    set_fitted_value(res.fitted, o.fit[i], res.parameters[i].value);
  }

  // Residuals, outliers, continuity gaps and dp's sign changes at the fit.
  std::vector<double> gaps;
  if (!force_residuals(by_sample, &gaps)) return unusable("at the fitted parameters");
  for (double g : gaps) res.max_continuity_gap = std::max(res.max_continuity_gap, std::abs(g));
  double ss = 0;
  for (double x : by_sample) ss += x * x;
  res.residual_rms = std::sqrt(ss / static_cast<double>(n));
  res.explained = var > 0 ? 1.0 - ss / static_cast<double>(n) / var : 0.0;
  if (o.huber_scale > 0)
    for (std::size_t i = 0; i < n; ++i) {
      const double rn = std::abs(by_sample[i]);
      const double w = rn <= o.huber_scale ? 1.0 : o.huber_scale / rn;  // psi(r)/r
      if (w < 0.1) res.outliers.push_back({i, r.t[i], r.f[i], r.f[i] - by_sample[i], w});
    }
  {
    // The simulated force at each sample is the measured one minus its residual.
    int prev = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double u = r.u[i], sim = r.f[i] - by_sample[i];
      const double dp = res.fitted.supply_pressure - ((u > 0) - (u < 0)) * sim / res.fitted.piston_area;
      const int sg = u == 0.0 ? 0 : (dp > 0) - (dp < 0);
      if (sg != 0 && prev != 0 && sg != prev) ++res.pressure_sign_changes;
      if (sg != 0) prev = sg;
    }
  }
  if (summary.termination_type == ceres::NO_CONVERGENCE || summary.termination_type == ceres::FAILURE) {
    res.status = FitStatus::no_convergence;
    res.message = "Ceres did not converge: " + summary.message;
    return res;
  }
  if (res.explained < 0.5) {
    std::ostringstream os;
    os << "the fitted model explains " << std::setprecision(3) << 100.0 * res.explained
       << " % of the record's force variance (residual RMS " << res.residual_rms << " N against a force standard deviation of "
       << std::sqrt(var) << " N): the record is not this actuator model's (check the columns' units and signs, "
       << "P_s and A_p with --fix, or start nearer with --initial)";
    res.status = FitStatus::model_mismatch;
    res.message = os.str();
    return res;
  }

  // Weak directions: SVD of the parameter columns of the (IRLS-weighted)
  // Jacobian with the initial forces' columns projected out.
  ceres::CRSMatrix jac;
  double c;
  std::vector<double> wresid;  // IRLS-weighted, for the residual variance
  if (!evaluate(&c, &wresid, &jac)) return unusable("the Jacobian at the fitted parameters");
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(static_cast<long>(rows), static_cast<long>(cols));
  for (int row = 0; row < jac.num_rows; ++row)
    for (int q = jac.rows[row]; q < jac.rows[row + 1]; ++q) J(row, jac.cols[q]) = jac.values[q];
  if (!J.allFinite()) return unusable("the Jacobian at the fitted parameters");
  Eigen::MatrixXd Jp = J.leftCols(static_cast<long>(k));
  {
    const Eigen::MatrixXd Jn = J.rightCols(static_cast<long>(S));
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(Jn);
    const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(Jn.rows(), Jn.cols());
    Jp -= Q * (Q.transpose() * Jp);
  }
  double wss = 0;  // weighted sample residuals
  for (std::size_t q = 0; q < rows; ++q)
    if (row_sample[q] >= 0) wss += wresid[q] * wresid[q];
  const double dof = std::max(1.0, static_cast<double>(n) - static_cast<double>(k + S));
  const double sigma = std::sqrt(wss / dof);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jp, Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  const Eigen::MatrixXd V = svd.matrixV();
  const double smax = sv(0);
  std::vector<bool> weak_dir(k, false);
  bool singular = false;
  for (std::size_t i = 0; i < k; ++i) {
    const double rel = smax > 0 ? sv(static_cast<long>(i)) / smax : 0.0;
    const bool sing = !(rel > 1e-8);
    const double log_std = sing ? INFINITY : sigma / sv(static_cast<long>(i));
    if (sing || log_std > o.weak_threshold) {
      weak_dir[i] = true;
      singular = singular || sing;
      res.weak_directions.push_back({{}, rel, log_std, direction_text(V.col(static_cast<long>(i)), o.fit)});
      for (std::size_t j = 0; j < k; ++j) res.weak_directions.back().loadings.push_back(V(static_cast<long>(j), static_cast<long>(i)));
    }
  }
  std::size_t weak_count = 0;
  for (std::size_t j = 0; j < k; ++j) {
    double load2 = 0, var_full = 0, var_strong = 0;
    for (std::size_t i = 0; i < k; ++i) {
      const double vj = V(static_cast<long>(j), static_cast<long>(i));
      if (weak_dir[i]) load2 += vj * vj;
      const double si = sv(static_cast<long>(i));
      if (si > 0 && std::isfinite(si)) {
        var_full += vj * vj * sigma * sigma / (si * si);
        if (!weak_dir[i]) var_strong += vj * vj * sigma * sigma / (si * si);
      }
    }
    FittedParameter& p = res.parameters[j];
    p.weak = load2 > 0.01;
    weak_count += p.weak;
    // Non-singular: the full covariance; singular: the strong directions'
    // (the error given the weak combination), and none for a weak parameter.
    if (!singular) p.std_error = p.value * std::sqrt(var_full), p.has_std_error = std::isfinite(p.std_error);
    else if (!p.weak) p.std_error = p.value * std::sqrt(var_strong), p.has_std_error = true;
  }
  if (weak_count > 0) {
    std::ostringstream os;
    os << "the record does not fix";
    for (const auto& w : res.weak_directions)
      os << " [" << w.text << "] (" << (std::isfinite(w.log_std) ? "std " : "singular, singular value ")
         << std::setprecision(3) << (std::isfinite(w.log_std) ? w.log_std : w.relative_singular_value)
         << (std::isfinite(w.log_std) ? " in log units" : " of the largest") << ")";
    os << "; weak:";
    for (const auto& p : res.parameters)
      if (p.weak) os << " " << p.name;
    os << (weak_count == k ? "; nothing is identifiable: fix some with --fix, or record a test that excites them (raisc design-bench)"
                           : "; the others are fitted with their standard errors");
    res.status = weak_count == k ? FitStatus::not_identifiable : FitStatus::partly_identified;
    res.message = os.str();
  }
  return res;
}

}  // namespace raisc
