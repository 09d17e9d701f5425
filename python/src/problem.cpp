// raisc.Problem's core: the tuning problem (studies/workflow/
// tune_workflow.hpp, roads_tuning_problem) evaluated one point or a batch
// at a time in raisc's batch evaluator (the task pool and the lanes).
#include <memory>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/config/config_error.hpp"
#include "core/config/option_section.hpp"
#include "studies/workflow/tune_workflow.hpp"
#include "python/src/bindings.hpp"

namespace raisc::python {

namespace {

/// The tune keys that shape the problem; the others are the optimiser's.
const std::vector<std::string>& problem_keys() {
  static const std::vector<std::string> v = {"realisations", "aggregate", "sprung_mass_scatter", "objective", "evaluator",
                                             "seed"};
  return v;
}

class TuningProblemCore {
 public:
  TuningProblemCore(const std::string& controller, std::vector<std::string> roads, py::object config, py::object set,
                    py::dict options, int threads)
      : roads_(std::move(roads)), threads_(threads) {
    checked_threads(threads);
    const ScenarioConfig base = resolve_config(config, set, controller);
    if (base.controller.gain_ranges().empty())
      throw ConfigError("controller=" + base.controller.type + ": has no tuned gains");
    // The options as `raisc tune`'s flags: the same keys, rules and messages.
    TuneWorkflowOptions wo;
    FieldRegistry reg;
    wo.describe(reg);
    std::vector<GivenValue> given;
    std::vector<std::string> labels;
    for (auto kv : options) {
      const std::string key = kv.first.cast<std::string>();
      if (kv.second.is_none()) continue;
      const Field* f = reg.find(key);
      const auto& pk = problem_keys();
      if (!f || std::find(pk.begin(), pk.end(), key) == pk.end()) {
        std::string keys;
        for (const auto& k : pk) keys += (keys.empty() ? "" : ", ") + k;
        throw ConfigError(key + ": " + (f ? "an option of the optimiser, not of the problem" : "unknown option") +
                          " (a Problem takes " + keys + ")");
      }
      const std::string text = flag_text(kv.second, key);
      YAML::Node v;
      if (f->type == "list") {
        v = YAML::Node(YAML::NodeType::Sequence);
        std::stringstream ss(text);
        for (std::string item; std::getline(ss, item, ',');) v.push_back(item);
      } else {
        v = YAML::Node(text);
      }
      given.push_back({f, v});
      labels.push_back(cli_flag(*f) + " " + text);
    }
    set_then_validate(given, [&] { return wo.validate(); }, [&](std::size_t i, const std::string& message) {
      throw ConfigError(i == given.size() ? message : labels[i] + ": " + message);
    });
    problem_ = roads_tuning_problem(base, roads_, wo.tune);
  }

  std::size_t dimension() const { return problem_->dimension(); }
  std::size_t constraints() const { return problem_->constraint_count(); }
  std::vector<double> lower() const { return problem_->lower_bounds(); }
  std::vector<double> upper() const { return problem_->upper_bounds(); }
  std::vector<std::string> names() const { return problem_->variable_names(); }
  const std::vector<std::string>& roads() const { return roads_; }

  /// Rows of (objective, g_1 .. g_m) for the rows of xs (n x dimension),
  /// every piece of every row a task of the batch evaluator; the rows' ok
  /// flags and statuses beside.
  py::tuple evaluate(py::array_t<double, py::array::c_style | py::array::forcecast> xs) const {
    const std::size_t d = dimension();
    if (xs.ndim() != 2 || static_cast<std::size_t>(xs.shape(1)) != d)
      throw ConfigError("x: expected points of " + std::to_string(d) + " gains (" + joined_names() + ")");
    const std::size_t n = static_cast<std::size_t>(xs.shape(0));
    std::vector<std::vector<double>> points(n, std::vector<double>(d));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < d; ++j) {
        const double v = xs.at(i, j);
        if (!std::isfinite(v)) throw ConfigError("x[" + std::to_string(i) + "][" + std::to_string(j) + "]: must be finite");
        points[i][j] = v;
      }
    const auto ev = call_released([&] { return evaluate_points(*problem_, points, threads_); });
    const std::size_t m = constraints();
    py::array_t<double> f({n, m + 1});
    auto fv = f.mutable_unchecked<2>();
    py::list ok, status;
    for (std::size_t i = 0; i < n; ++i) {
      fv(i, 0) = ev[i].objective;
      for (std::size_t k = 0; k < m; ++k) fv(i, k + 1) = ev[i].constraints[k];
      ok.append(ev[i].ok);
      status.append(ev[i].status);
    }
    return py::make_tuple(f, ok, status);
  }

 private:
  std::string joined_names() const {
    std::string s;
    for (const auto& n : names()) s += (s.empty() ? "" : ", ") + n;
    return s;
  }
  std::vector<std::string> roads_;
  int threads_;
  std::unique_ptr<Problem> problem_;
};

}  // namespace

void bind_problem(py::module_& m) {
  py::class_<TuningProblemCore>(m, "_TuningProblem")
      .def(py::init<const std::string&, std::vector<std::string>, py::object, py::object, py::dict, int>(),
           py::arg("controller"), py::arg("roads"), py::arg("config"), py::arg("set"), py::arg("options"), py::arg("threads"))
      .def_property_readonly("dimension", &TuningProblemCore::dimension)
      .def_property_readonly("constraint_count", &TuningProblemCore::constraints)
      .def_property_readonly("lower", &TuningProblemCore::lower)
      .def_property_readonly("upper", &TuningProblemCore::upper)
      .def_property_readonly("names", &TuningProblemCore::names)
      .def("evaluate", &TuningProblemCore::evaluate, py::arg("xs"));
}

}  // namespace raisc::python
