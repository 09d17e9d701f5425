#pragma once
// An optimisation problem as a small value (pagmo2's shape): box bounds, one
// objective to minimise and inequality constraints g(x) <= 0.
//
// evaluate() must be safe to call from several threads at once. A point
// the model cannot score (a diverged simulation, a design that cannot be
// built) is not an exception: it comes back as an Evaluation with ok =
// false, a finite worst-case objective and positive constraint values, so
// it loses to every feasible point and never wins as a NaN would.
#include <string>
#include <vector>

namespace raisc {

struct Evaluation {
  double objective = 0.0;           ///< the objective (the first one of a multi-objective problem)
  std::vector<double> constraints;  ///< g_i(x); feasible when all <= 0
  bool ok = true;                   ///< false: the model failed at x
  std::string status = "ok";        ///< "ok" or what failed
  std::vector<double> objectives;   ///< every objective when Problem::objective_count() > 1, else empty

  /// Sum of max(0, g_i): 0 for a feasible point.
  double violation() const;
  bool feasible() const { return violation() == 0.0; }
};

/// Feasibility rules (Deb): a feasible point beats an infeasible one; two
/// feasible points compare by objective; two infeasible ones by total
/// violation. Ties keep the first (strict "better").
bool better(const Evaluation& a, const Evaluation& b);

class Problem {
 public:
  virtual ~Problem() = default;
  virtual std::size_t dimension() const = 0;
  virtual std::vector<double> lower_bounds() const = 0;
  virtual std::vector<double> upper_bounds() const = 0;
  virtual std::size_t constraint_count() const = 0;
  /// Objectives to minimise together (a Pareto front, optimize/algorithm/
  /// nsga2.hpp); 1 for a single-objective problem.
  virtual std::size_t objective_count() const { return 1; }
  virtual std::vector<std::string> variable_names() const;
  virtual Evaluation evaluate(const std::vector<double>& x) const = 0;

  /// The independent pieces of one evaluation (a tuning problem: one road
  /// realisation each), which the batch evaluator runs apart, on any thread
  /// or MPI rank, as bytes: combine(x, {evaluate_piece(x, 0), ...}) must
  /// equal evaluate(x) exactly. Default: one piece, evaluate(x) itself.
  virtual std::size_t pieces() const { return 1; }
  virtual std::string evaluate_piece(const std::vector<double>& x, std::size_t k) const;
  virtual Evaluation combine(const std::vector<double>& x, const std::vector<std::string>& pieces) const;

  /// One piece of one decision vector: evaluate_piece(*x, k).
  struct PieceRef {
    const std::vector<double>* x;
    std::size_t k;
  };
  /// How many pieces evaluate_pieces takes together at best (the tuning
  /// problem: the simulator's lane count); 1: one by one.
  virtual std::size_t piece_group() const { return 1; }
  /// evaluate_piece of each, in order, exactly (the tuning problem runs
  /// them in simulator lanes). Default: one by one.
  virtual std::vector<std::string> evaluate_pieces(const std::vector<PieceRef>& refs) const;
};

/// An evaluation as bytes (exact doubles) and back.
std::string evaluation_bytes(const Evaluation& e);
Evaluation evaluation_from_bytes(const std::string& b);

}  // namespace raisc
