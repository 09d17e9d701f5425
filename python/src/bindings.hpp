#pragma once
// The Python package's extension module `raisc._raisc` (docs/python.md):
// what every binding shares. Python values become YAML nodes and go
// through the same registries as the CLI's flags and the study keys, so a
// key has one spelling, one type rule and one error message everywhere.
#include <exception>
#include <optional>
#include <string>
#include <utility>

#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include "core/config/field_registry.hpp"
#include "core/parallel/interrupt.hpp"
#include "core/scenario/yaml_config.hpp"

namespace raisc::python {

namespace py = pybind11;

/// A Python value as YAML: a dict (str keys) a mapping, a list or tuple a
/// sequence, None null, bool true/false, int and float (numpy's scalars
/// too) their text (a float as Python's repr: 2.0, 1e-05), str itself.
/// ConfigError naming `where` for any other type.
YAML::Node to_yaml(py::handle v, const std::string& where);
/// A YAML node as Python: a mapping a dict, a sequence a list, a scalar an
/// int, a float, a bool (true, false) or else its text.
py::object from_yaml(const YAML::Node& n);
/// A field's current value as Python, by the field's type.
py::object field_value(const Field& f);
/// A value as the text of `--set path=TEXT`: flow YAML.
std::string set_text(py::handle v, const std::string& where);
/// A value as the text of a workflow flag: a list's items comma-separated
/// (as the CLI takes them), a bool true/false, a number as Python's repr.
std::string flag_text(py::handle v, const std::string& where);

/// The configuration of `config` (None: the defaults; a dict nested as
/// the YAML file; a path to one) then `set` (a dict of dotted keys, each
/// as `--set key=value`), in the CLI's order: controller.type when
/// `controller` is given, the file or dict, controller.type again, the
/// sets; then validated. Errors: ConfigError with the CLI's message (a
/// dict's values are located as "config"). A fitted actuator's weak
/// parameters are a Python UserWarning.
ScenarioConfig resolve_config(py::handle config, py::handle set, const std::string& controller = "");

/// `threads` when it lies in [0, kMaxThreads] (0: every core), else
/// ConfigError with the CLI's rule (threads_rule).
int checked_threads(int threads);

/// Whether this is Python's main thread (the only one that sees signals).
bool on_main_thread();

namespace detail {
/// While alive (on the main thread, around a call with the GIL released):
/// SIGINT is raisc's, which requests an interrupt (core/parallel/
/// interrupt.hpp); Python's handler is back when it ends.
class SigintScope {
 public:
  SigintScope();
  ~SigintScope();
  SigintScope(const SigintScope&) = delete;
  SigintScope& operator=(const SigintScope&) = delete;
  /// Whether a SIGINT arrived while it was alive.
  static bool seen();

 private:
  struct Saved;
  Saved* saved_;
};
/// After a call a SIGINT interrupted: clears the interrupt, lets Python's
/// own handler see the signal and raises what it raised (KeyboardInterrupt
/// by default; KeyboardInterrupt when it raised nothing).
[[noreturn]] void raise_interrupt();
}  // namespace detail

/// Runs f with the GIL released, on this thread. On Python's main thread a
/// Ctrl-C meanwhile requests an interrupt (core/parallel/interrupt.hpp: the
/// task pool hands out no more tasks, a run ends within 2^14 steps) and
/// raises KeyboardInterrupt once f has stopped. f must not touch Python
/// objects.
template <class F>
auto call_released(F&& f) -> decltype(f()) {
  using R = decltype(f());
  if (!on_main_thread()) {
    py::gil_scoped_release nogil;
    return f();
  }
  std::optional<R> result;
  std::exception_ptr error;
  bool interrupted = false;
  {
    detail::SigintScope sigint;
    py::gil_scoped_release nogil;
    try {
      result.emplace(f());
    } catch (...) {
      error = std::current_exception();
    }
    interrupted = detail::SigintScope::seen();
  }
  if (interrupted) detail::raise_interrupt();
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

// The parts of the module, each in its file.
void bind_runs(py::module_& m);       // run.cpp: Run, simulate, simulate_many, keys, resolve
void bind_problem(py::module_& m);    // problem.cpp: the tuning problem
void bind_workflows(py::module_& m);  // workflows.cpp: the CLI's workflows, classify, fit, studies, tables

}  // namespace raisc::python
