#include "optimize/fitting/actuator_fit.hpp"

#include <Eigen/Dense>
#include <ceres/ceres.h>
#include <cmath>
#include <sstream>

#include "core/config/config_error.hpp"
#include "core/model/actuator_force_model.hpp"

namespace raisc {

const char* to_string(FitStatus s) {
  switch (s) {
    case FitStatus::ok: return "ok";
    case FitStatus::not_identifiable: return "not_identifiable";
    case FitStatus::no_convergence: return "no_convergence";
  }
  return "unknown";
}

std::string ActuatorFitOptions::validate() const {
  if (fit.empty()) return "--fit: name at least one of alpha, C_tp, Cd_w";
  for (const auto& f : fit)
    if (f != "alpha" && f != "C_tp" && f != "Cd_w")
      return "--fit " + f + ": not a fitted parameter (alpha, C_tp, Cd_w)";
  if (auto e = initial.validate(); !e.empty()) return e;
  if (!(huber_scale >= 0)) return "--loss huber:SCALE: scale must be > 0";
  if (max_iterations < 1) return "max_iterations: must be >= 1";
  return {};
}

namespace {

double nominal(const ActuatorParams& a, const std::string& name) {
  if (name == "alpha") return a.alpha;
  if (name == "C_tp") return a.leakage;
  return a.orifice_coefficient();
}

struct ForceResidual {
  const BenchRecord* rec;
  const std::vector<double>* weights;
  ActuatorParams fixed;
  int idx_alpha = -1, idx_ctp = -1, idx_cdw = -1;
  double scale = 1.0;

  template <class T>
  bool operator()(T const* const* params, T* residuals) const {
    using std::exp;
    const T* lp = params[0];
    ActuatorForceParams<T> p{idx_alpha >= 0 ? exp(lp[idx_alpha]) : T(fixed.alpha),
                             idx_ctp >= 0 ? exp(lp[idx_ctp]) : T(fixed.leakage),
                             idx_cdw >= 0 ? exp(lp[idx_cdw]) : T(fixed.orifice_coefficient()),
                             fixed.supply_pressure, fixed.piston_area, fixed.fluid_density};
    std::vector<T> sim;
    simulate_actuator_force(p, rec->t, rec->u, rec->v, params[1][0], sim);
    for (std::size_t i = 0; i < sim.size(); ++i)
      residuals[i] = T((*weights)[i] / scale) * (T(rec->f[i]) - sim[i]);
    return true;
  }
};

}  // namespace

ActuatorFitResult fit_actuator(const BenchRecord& r, const ActuatorFitOptions& o) {
  if (auto e = o.validate(); !e.empty()) throw ConfigError(e);
  const std::size_t n = r.t.size(), k = o.fit.size();
  if (n < 50) throw ConfigError("fit-actuator: the record has " + std::to_string(n) + " samples, needs at least 50");
  ActuatorFitResult res;
  // Excitation checks that need no fit.
  auto spread = [](const std::vector<double>& x) {
    double lo = x[0], hi = x[0];
    for (double y : x) lo = std::min(lo, y), hi = std::max(hi, y);
    return hi - lo;
  };
  const bool fit_cdw = std::find(o.fit.begin(), o.fit.end(), "Cd_w") != o.fit.end();
  if (fit_cdw && spread(r.u) == 0.0) {
    res.status = FitStatus::not_identifiable;
    res.message = "the valve command is constant (" + std::to_string(r.u[0]) +
                  " m): the valve gain Cd_w is not identifiable from this record (vary the command, or --fix it)";
    return res;
  }

  ForceResidual functor;
  functor.rec = &r;
  std::vector<double> weights(n, 1.0);
  functor.weights = &weights;
  functor.fixed = o.initial;
  for (std::size_t i = 0; i < k; ++i) {
    if (o.fit[i] == "alpha") functor.idx_alpha = static_cast<int>(i);
    if (o.fit[i] == "C_tp") functor.idx_ctp = static_cast<int>(i);
    if (o.fit[i] == "Cd_w") functor.idx_cdw = static_cast<int>(i);
  }
  double mean = 0, var = 0;
  for (double f : r.f) mean += f;
  mean /= n;
  for (double f : r.f) var += (f - mean) * (f - mean);
  functor.scale = std::max(std::sqrt(var / n), 1e-9);

  std::vector<double> logp(k);
  for (std::size_t i = 0; i < k; ++i) {
    res.parameters.push_back({o.fit[i], 0.0, 0.0, nominal(o.initial, o.fit[i])});
    logp[i] = std::log(nominal(o.initial, o.fit[i]));
  }
  double f0 = r.f[0];

  auto* cost = new ceres::DynamicAutoDiffCostFunction<ForceResidual, 4>(new ForceResidual(functor));
  cost->AddParameterBlock(static_cast<int>(k));
  cost->AddParameterBlock(1);
  cost->SetNumResiduals(static_cast<int>(n));
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, logp.data(), &f0);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  so.function_tolerance = 1e-14;
  so.parameter_tolerance = 1e-14;
  so.gradient_tolerance = 1e-16;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  // The model on this record: false when it cannot be evaluated (a force
  // that leaves the finite numbers, e.g. samples too far apart for the
  // actuator's time constant), never a read of an empty result.
  auto evaluate = [&](double* c, std::vector<double>* resid, ceres::CRSMatrix* jac) {
    if (!problem.Evaluate(ceres::Problem::EvaluateOptions(), c, resid, nullptr, jac) || !std::isfinite(*c)) return false;
    if (resid && resid->size() != n) return false;
    if (jac && (jac->num_rows != static_cast<int>(n) || jac->num_cols < static_cast<int>(k))) return false;
    return true;
  };
  auto unusable = [&](const std::string& where) {
    std::ostringstream os;
    os << "the actuator model cannot be evaluated on this record (" << where << ": the simulated force is not finite; "
       << "sample interval " << (r.t.back() - r.t.front()) / static_cast<double>(n - 1)
       << " s, the force equation needs samples well inside its time constant, about a millisecond)";
    res.status = FitStatus::not_identifiable;
    res.message = os.str();
    return res;
  };
  {
    double c0;
    if (!evaluate(&c0, nullptr, nullptr)) return unusable("at the initial parameters");
  }
  // Huber by IRLS: solve, reweight from the residuals, until the weights settle.
  const int outer = o.huber_scale > 0 ? 30 : 1;
  for (int it = 0; it < outer; ++it) {
    ceres::Solve(so, &problem, &summary);
    res.iterations += static_cast<int>(summary.iterations.size());
    if (o.huber_scale <= 0) break;
    std::vector<double> resid;
    double c;
    // Unweighted residuals in newtons at the current point.
    std::vector<double> w_save = weights;
    std::fill(weights.begin(), weights.end(), 1.0);
    if (!evaluate(&c, &resid, nullptr)) return unusable("during the robust reweighting");
    double change = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double rn = std::abs(resid[i]) * functor.scale;
      const double w = rn <= o.huber_scale ? 1.0 : std::sqrt(o.huber_scale / rn);
      change = std::max(change, std::abs(w - w_save[i]));
      weights[i] = w;
    }
    if (change < 1e-6) break;
  }
  res.termination = ceres::TerminationTypeToString(summary.termination_type);
  res.final_cost = summary.final_cost;
  res.initial_force = f0;
  if (summary.termination_type == ceres::NO_CONVERGENCE || summary.termination_type == ceres::FAILURE) {
    res.status = FitStatus::no_convergence;
    res.message = "Ceres did not converge: " + summary.message;
  }
  // Residual RMS in newtons (unweighted).
  {
    std::vector<double> w_save = weights;
    std::fill(weights.begin(), weights.end(), 1.0);
    std::vector<double> resid;
    double c;
    if (!evaluate(&c, &resid, nullptr)) return unusable("at the fitted parameters");
    double s = 0;
    for (double x : resid) s += x * x * functor.scale * functor.scale;
    res.residual_rms = std::sqrt(s / n);
    weights = w_save;
  }
  res.fitted = o.initial;
  for (std::size_t i = 0; i < k; ++i) {
    const double v = std::exp(logp[i]);
    res.parameters[i].value = v;
    if (o.fit[i] == "alpha") res.fitted.alpha = v;
    if (o.fit[i] == "C_tp") res.fitted.leakage = v;
    if (o.fit[i] == "Cd_w") res.fitted.valve_width = v / res.fitted.discharge_coefficient;
  }
  // Identifiability: the singular values of the Jacobian in log parameters.
  ceres::CRSMatrix jac;
  double c;
  if (!evaluate(&c, nullptr, &jac)) return unusable("the Jacobian at the fitted parameters");
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(jac.num_rows, jac.num_cols);
  for (int row = 0; row < jac.num_rows; ++row)
    for (int q = jac.rows[row]; q < jac.rows[row + 1]; ++q) J(row, jac.cols[q]) = jac.values[q];
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J.leftCols(static_cast<long>(k)), Eigen::ComputeThinV);
  const auto& sv = svd.singularValues();
  const double cond = sv(sv.size() - 1) > 0 ? sv(0) / sv(sv.size() - 1) : INFINITY;
  if (!(cond < 1e8)) {
    const Eigen::VectorXd null = svd.matrixV().col(static_cast<long>(k) - 1);
    std::string who;
    for (std::size_t i = 0; i < k; ++i)
      if (std::abs(null(static_cast<long>(i))) > 0.2) who += (who.empty() ? "" : ", ") + o.fit[i];
    std::ostringstream os;
    os << "the record does not separate " << who << " (Jacobian condition number " << cond
       << "): fix one of them with --fix, or record a test that excites it (valve command and piston motion)";
    res.status = FitStatus::not_identifiable;
    res.message = os.str();
    return res;
  }
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance cov(co);
  std::vector<std::pair<const double*, const double*>> blocks = {{logp.data(), logp.data()}};
  if (!cov.Compute(blocks, &problem)) {
    res.status = FitStatus::not_identifiable;
    res.message = "ceres::Covariance: the covariance of the fitted parameters is rank deficient";
    return res;
  }
  std::vector<double> cm(k * k);
  cov.GetCovarianceBlock(logp.data(), logp.data(), cm.data());
  const double dof = static_cast<double>(n) - static_cast<double>(k) - 1.0;
  const double sigma2 = 2.0 * summary.final_cost / dof;
  for (std::size_t i = 0; i < k; ++i)
    res.parameters[i].std_error = res.parameters[i].value * std::sqrt(std::max(0.0, cm[i * k + i] * sigma2));
  return res;
}

}  // namespace raisc
