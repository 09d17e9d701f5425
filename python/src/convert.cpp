// Python values <-> YAML, configurations from Python arguments.
#include <signal.h>

#include <atomic>
#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

#include <pybind11/stl.h>

#include "core/config/config_error.hpp"
#include "core/config/work_limits.hpp"
#include "python/src/bindings.hpp"

namespace raisc::python {

namespace {

std::string type_name(py::handle v) { return py::str(py::type::handle_of(v).attr("__name__")).cast<std::string>(); }

bool is_numpy_scalar(py::handle v, const char* abstract) {
  // numpy's integer and floating scalars (not Python's int and float subclasses)
  static py::object* numpy = [] {  // kept for the process (never destroyed after the interpreter)
    try {
      return new py::object(py::module_::import("numpy"));
    } catch (const py::error_already_set&) {
      return new py::object();
    }
  }();
  return *numpy && py::isinstance(v, numpy->attr(abstract));
}

std::string scalar_text(py::handle v, const std::string& where) {
  if (py::isinstance<py::bool_>(v) || is_numpy_scalar(v, "bool_")) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v) || is_numpy_scalar(v, "integer")) return py::str(py::int_(py::reinterpret_borrow<py::object>(v))).cast<std::string>();
  if (py::isinstance<py::float_>(v) || is_numpy_scalar(v, "floating"))
    return py::repr(py::float_(py::reinterpret_borrow<py::object>(v))).cast<std::string>();
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  throw ConfigError(where + ": a Python " + type_name(v) +
                    " is not a configuration value (a number, text, bool, list or dict)");
}

bool is_sequence(py::handle v) {
  return !py::isinstance<py::str>(v) && !py::isinstance<py::bytes>(v) && !py::isinstance<py::dict>(v) &&
         (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v) || py::hasattr(v, "tolist"));
}

}  // namespace

YAML::Node to_yaml(py::handle v, const std::string& where) {
  if (v.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::dict>(v)) {
    YAML::Node n(YAML::NodeType::Map);
    for (auto kv : py::reinterpret_borrow<py::dict>(v)) {
      if (!py::isinstance<py::str>(kv.first))
        throw ConfigError(where + ": a key of a " + type_name(kv.first) + " (keys are text, as in a YAML file)");
      const std::string key = kv.first.cast<std::string>();
      n[key] = to_yaml(kv.second, where);
    }
    return n;
  }
  if (is_sequence(v)) {
    py::object items = py::reinterpret_borrow<py::object>(v);
    if (py::hasattr(v, "tolist") && !py::isinstance<py::list>(v) && !py::isinstance<py::tuple>(v)) {
      items = items.attr("tolist")();  // a numpy array or scalar
      if (!py::isinstance<py::list>(items)) return YAML::Node(scalar_text(items, where));
    }
    YAML::Node n(YAML::NodeType::Sequence);
    for (auto x : items) n.push_back(to_yaml(x, where));
    return n;
  }
  return YAML::Node(scalar_text(v, where));
}

py::object from_yaml(const YAML::Node& n) {
  if (!n || n.IsNull()) return py::none();
  if (n.IsMap()) {
    py::dict d;
    for (const auto& kv : n) d[py::str(kv.first.Scalar())] = from_yaml(kv.second);
    return d;
  }
  if (n.IsSequence()) {
    py::list l;
    for (const auto& x : n) l.append(from_yaml(x));
    return l;
  }
  const std::string& s = n.Scalar();
  if (n.Tag() == "!") return py::str(s);  // quoted in the YAML: text
  long long i = 0;
  if (auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), i); ec == std::errc() && p == s.data() + s.size() && !s.empty())
    return py::int_(i);
  double d = 0.0;
  if (auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), d); ec == std::errc() && p == s.data() + s.size() && !s.empty())
    return py::float_(d);
  if (s == "true") return py::bool_(true);
  if (s == "false") return py::bool_(false);
  return py::str(s);
}

py::object field_value(const Field& f) {
  const YAML::Node v = f.get();
  if (f.type == "flag") return py::bool_(v.as<bool>());
  if (f.type == "text") return py::str(v.IsScalar() ? v.Scalar() : std::string());
  if (f.type == "list" && v.IsSequence()) {
    py::list l;
    for (const auto& x : v) l.append(from_yaml(x));
    return l;
  }
  return from_yaml(v);
}

std::string set_text(py::handle v, const std::string& where) {
  const YAML::Node n = to_yaml(v, where);
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter em;
  em << YAML::Flow << n;
  return em.c_str();
}

std::string flag_text(py::handle v, const std::string& where) {
  if (is_sequence(v)) {
    std::string s;
    py::object items = py::reinterpret_borrow<py::object>(v);
    if (py::hasattr(v, "tolist") && !py::isinstance<py::list>(v) && !py::isinstance<py::tuple>(v)) items = items.attr("tolist")();
    for (auto x : items) s += (s.empty() ? "" : ",") + scalar_text(x, where);
    return s;
  }
  return scalar_text(v, where);
}

ScenarioConfig resolve_config(py::handle config, py::handle set, const std::string& controller) {
  ScenarioConfig cfg;
  ConfigSources src;
  const SourceMark ctl{"controller=" + controller, 0, 0};
  if (!controller.empty()) apply_value("controller.type", YAML::Node(controller), ctl, cfg, src);
  if (!config.is_none()) {
    if (py::isinstance<py::dict>(config)) {
      apply_yaml(to_yaml(config, "config"), "config", cfg, src);
    } else if (py::isinstance<py::str>(config) || py::hasattr(config, "__fspath__")) {
      const std::string path = py::str(py::module_::import("os").attr("fspath")(config)).cast<std::string>();
      load_yaml_file(path, cfg, src);
    } else {
      throw ConfigError("config: expected a dict nested as the YAML file, the path of one, or a raisc.Config (got a " +
                        type_name(config) + ")");
    }
    if (!src.weak_actuator_parameters.empty()) {
      std::string names;
      for (const auto& w : src.weak_actuator_parameters) names += (names.empty() ? "" : ", ") + w;
      const std::string m = src.weak_mark.str() + ": weak: " + names +
                            ": the fit that wrote this actuator did not determine these; their values are its start";
      if (PyErr_WarnEx(PyExc_UserWarning, m.c_str(), 1) != 0) throw py::error_already_set();
    }
  }
  if (!controller.empty()) apply_value("controller.type", YAML::Node(controller), ctl, cfg, src);
  if (!set.is_none()) {
    if (!py::isinstance<py::dict>(set))
      throw ConfigError("set: expected a dict of dotted keys, e.g. {'vehicle.sprung_mass': 350} (got a " + type_name(set) + ")");
    for (auto kv : py::reinterpret_borrow<py::dict>(set)) {
      if (!py::isinstance<py::str>(kv.first))
        throw ConfigError("set: a key of a " + type_name(kv.first) + " (keys are dotted paths, e.g. 'vehicle.sprung_mass')");
      const std::string key = kv.first.cast<std::string>();
      apply_assignment(key + "=" + set_text(kv.second, "--set " + key), cfg, src);
    }
  }
  check_valid(cfg, src);
  return cfg;
}

namespace detail {

namespace {
std::atomic<bool> sigint_seen{false};
extern "C" void on_sigint(int) {  // async-signal-safe: two lock-free atomic stores
  sigint_seen.store(true);
  request_interrupt();
}
}  // namespace

struct SigintScope::Saved {
  struct sigaction old;
};

SigintScope::SigintScope() : saved_(new Saved) {
  sigint_seen.store(false);
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &saved_->old);
}

SigintScope::~SigintScope() {
  sigaction(SIGINT, &saved_->old, nullptr);
  delete saved_;
}

bool SigintScope::seen() { return sigint_seen.load(); }

void raise_interrupt() {
  clear_interrupt();
  PyErr_SetInterrupt();  // Python's own SIGINT handler runs at the next check
  if (PyErr_CheckSignals() == 0) PyErr_SetNone(PyExc_KeyboardInterrupt);
  throw py::error_already_set();
}

}  // namespace detail

int checked_threads(int threads) {
  if (auto e = threads_rule(threads); !e.empty()) throw ConfigError(e);
  return threads;
}

bool on_main_thread() {
  static py::object* threading = new py::object(py::module_::import("threading"));  // kept for the process
  return threading->attr("current_thread")().is(threading->attr("main_thread")());
}

}  // namespace raisc::python
