// raisc.simulate, raisc.simulate_many, raisc.keys, raisc.Config's
// resolution, and the Run they give.
#include <omp.h>

#include <chrono>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/config/config_error.hpp"
#include "core/parallel/ranks.hpp"
#include "core/parallel/task_pool.hpp"
#include "core/scenario/metric_columns.hpp"
#include "core/scenario/run_scenario.hpp"
#include "core/scenario/trace.hpp"
#include "studies/runner/stage_kinds.hpp"
#include "studies/runner/study_spec.hpp"
#include "studies/workflow/simulate_workflow.hpp"
#include "python/src/bindings.hpp"

namespace raisc::python {

namespace {

/// A run as Python sees it: status, metrics by column name, the seeds and,
/// when asked for, the trace as columns (numpy arrays over this object's
/// memory: not copied).
struct Run {
  std::string status, message, controller, layout;
  std::uint64_t seed = 0, road_seed = 0, sensor_seed = 0;
  bool constraints_ok = false;
  std::vector<std::string> metric_names;
  std::vector<double> metric_values;
  bool traced = false;
  std::vector<std::string> trace_names;        ///< the trace CSV's columns, true_class apart
  std::vector<std::vector<double>> trace_data;  ///< one vector per name
  std::vector<char> true_class;                 ///< the road's class at each row ('?' unlabelled)
};

Run make_run(const ScenarioConfig& cfg, const ScenarioRun& sr, const Trace* trace) {
  Run r;
  r.status = to_string(sr.result.status);
  r.message = sr.result.message;
  r.controller = cfg.controller.type;
  r.layout = to_string(cfg.vehicle.layout);
  r.seed = cfg.simulation.seed;
  r.road_seed = sr.road_seed;
  r.sensor_seed = sr.sensor_seed;
  r.constraints_ok = sr.result.metrics.constraints_ok;
  for (const auto& c : metric_columns(cfg.vehicle.layout)) {
    r.metric_names.push_back(c.name);
    r.metric_values.push_back(c.get(sr.result.metrics));
  }
  if (!trace) return r;
  r.traced = true;
  if (trace->layout == VehicleLayout::quarter) {
    // The names of trace_csv_header() (one home), true_class apart; the
    // fields below are TraceRow's in that order, controller_mode last.
    std::stringstream header(trace_csv_header());
    for (std::string name; std::getline(header, name, ',');)
      if (name != "true_class") r.trace_names.push_back(name);
    static constexpr double TraceRow::*fields[] = {&TraceRow::t,  &TraceRow::road, &TraceRow::xb, &TraceRow::vb,
                                                   &TraceRow::xw, &TraceRow::vw,   &TraceRow::fa, &TraceRow::stroke,
                                                   &TraceRow::body_acc, &TraceRow::wheel_acc, &TraceRow::command,
                                                   &TraceRow::tire_load_ratio};
    if (r.trace_names.size() != std::size(fields) + 1) throw std::logic_error("raisc.Run: the trace's columns changed");
    r.trace_data.assign(r.trace_names.size(), std::vector<double>(trace->rows.size()));
    for (std::size_t i = 0; i < trace->rows.size(); ++i) {
      const TraceRow& row = trace->rows[i];
      for (std::size_t c = 0; c < std::size(fields); ++c) r.trace_data[c][i] = row.*fields[c];
      r.trace_data.back()[i] = row.controller_mode;
      r.true_class.push_back(row.road_class);
    }
  } else {
    r.trace_names = {"t_s"};
    for (const auto& c : car_trace_columns(trace->layout)) r.trace_names.push_back(c);
    r.trace_data.assign(r.trace_names.size(), std::vector<double>(trace->car_rows.size()));
    for (std::size_t i = 0; i < trace->car_rows.size(); ++i) {
      const CarTraceRow& row = trace->car_rows[i];
      r.trace_data[0][i] = row.t;
      for (std::size_t c = 0; c < row.values.size(); ++c) r.trace_data[c + 1][i] = row.values[c];
      r.true_class.push_back(row.road_class);
    }
  }
  return r;
}

py::dict metrics_of(const Run& r) {
  py::dict d;
  for (std::size_t i = 0; i < r.metric_names.size(); ++i) d[py::str(r.metric_names[i])] = r.metric_values[i];
  return d;
}

/// The trace columns as arrays over the run's memory (`self` keeps it alive).
py::object trace_of(py::object self) {
  const Run& r = self.cast<const Run&>();
  if (!r.traced) return py::none();
  py::dict d;
  for (std::size_t c = 0; c < r.trace_names.size(); ++c) {
    const auto& v = r.trace_data[c];
    d[py::str(r.trace_names[c])] = py::array_t<double>({v.size()}, {sizeof(double)}, v.data(), self);
  }
  d["true_class"] = py::array(py::dtype("S1"), {r.true_class.size()}, {sizeof(char)}, r.true_class.data(), self);
  return d;
}

py::tuple run_state(py::object self) {
  const Run& r = self.cast<const Run&>();
  py::list data;
  for (const auto& v : r.trace_data) data.append(py::bytes(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double)));
  return py::make_tuple(r.status, r.message, r.controller, r.layout, r.seed, r.road_seed, r.sensor_seed, r.constraints_ok,
                        r.metric_names, r.metric_values, r.traced, r.trace_names, data,
                        py::bytes(r.true_class.data(), r.true_class.size()));
}

Run run_from_state(const py::tuple& t) {
  if (t.size() != 14) throw std::runtime_error("raisc.Run: a pickled state of another version");
  Run r;
  r.status = t[0].cast<std::string>();
  r.message = t[1].cast<std::string>();
  r.controller = t[2].cast<std::string>();
  r.layout = t[3].cast<std::string>();
  r.seed = t[4].cast<std::uint64_t>();
  r.road_seed = t[5].cast<std::uint64_t>();
  r.sensor_seed = t[6].cast<std::uint64_t>();
  r.constraints_ok = t[7].cast<bool>();
  r.metric_names = t[8].cast<std::vector<std::string>>();
  r.metric_values = t[9].cast<std::vector<double>>();
  r.traced = t[10].cast<bool>();
  r.trace_names = t[11].cast<std::vector<std::string>>();
  for (auto b : t[12].cast<py::list>()) {
    const std::string s = b.cast<std::string>();
    std::vector<double> v(s.size() / sizeof(double));
    std::memcpy(v.data(), s.data(), v.size() * sizeof(double));
    r.trace_data.push_back(std::move(v));
  }
  const std::string tc = t[13].cast<std::string>();
  r.true_class.assign(tc.begin(), tc.end());
  return r;
}

/// A checked thread count with 0 as every core.
int threads_of(int threads) { return checked_threads(threads) > 0 ? threads : omp_get_max_threads(); }

py::list keys_of(const std::string& controller, const std::string& layout, py::object stage) {
  py::list out;
  if (!stage.is_none()) {
    const std::string want = stage.cast<std::string>();
    bool known = false;
    for (const auto& k : stage_kinds()) {
      if (k.section.empty() || (want != "all" && want != k.name && want != k.section)) continue;
      known = true;
      StudyStage st;
      FieldRegistry reg;
      k.describe(st, reg);
      for (const auto& f : reg.fields()) {
        py::dict d;
        d["path"] = k.section + "." + f.path;
        d["key"] = f.path;
        d["type"] = f.type;
        d["unit"] = f.unit;
        d["default"] = field_value(f);
        d["doc"] = f.doc;
        d["flag"] = cli_flag(f);
        out.append(d);
      }
    }
    if (!known) {
      std::string kinds;
      for (const auto& k : stage_kinds())
        if (!k.section.empty()) kinds += (kinds.empty() ? "" : ", ") + k.name;
      throw ConfigError("stage=" + want + ": must be all or a stage kind with a section (" + kinds + ")");
    }
    return out;
  }
  ScenarioConfig cfg;
  ConfigSources src;
  apply_value("controller.type", YAML::Node(controller), {"controller=" + controller, 0, 0}, cfg, src);
  apply_value("vehicle.layout", YAML::Node(layout), {"layout=" + layout, 0, 0}, cfg, src);
  const FieldRegistry reg = cfg.registry();  // kept: fields() refers into it
  for (const auto& f : reg.fields()) {
    py::dict d;
    d["path"] = f.path;
    d["type"] = f.type;
    d["unit"] = f.unit;
    d["default"] = field_value(f);
    d["doc"] = f.doc;
    out.append(d);
  }
  return out;
}

}  // namespace

void bind_runs(py::module_& m) {
  py::class_<Run>(m, "Run", "One closed-loop run: status, metrics (the metric columns of the CSV tables), seeds, trace.")
      .def_readonly("status", &Run::status, "ok, diverged, invalid or error (the CSV tables' status)")
      .def_readonly("message", &Run::message, "why the run is not ok ('' when it is)")
      .def_readonly("controller", &Run::controller)
      .def_readonly("layout", &Run::layout, "vehicle.layout: quarter, half or full")
      .def_readonly("seed", &Run::seed, "simulation.seed")
      .def_readonly("road_seed", &Run::road_seed)
      .def_readonly("sensor_seed", &Run::sensor_seed)
      .def_readonly("constraints_ok", &Run::constraints_ok)
      .def_property_readonly("metrics", &metrics_of, "dict of float by metric column name (the unit is the suffix)")
      .def_property_readonly("trace", &trace_of,
                             "dict of numpy arrays by trace column (over the run's memory, not copied), or None")
      .def(py::pickle([](py::object self) { return run_state(self); },
                      [](const py::tuple& t) { return run_from_state(t); }))
      .def("__repr__", [](const Run& r) {
        std::string s = "raisc.Run(status='" + r.status + "', controller='" + r.controller + "'";
        if (!r.metric_values.empty()) s += ", " + r.metric_names[0] + "=" + py::repr(py::float_(r.metric_values[0])).cast<std::string>();
        return s + ")";
      });

  m.def("_simulate", [](py::object config, py::object set, bool trace) {
    const ScenarioConfig cfg = resolve_config(config, set);
    auto sim = call_released([&] { return simulate_run(cfg, std::nullopt, {trace, false}); });
    return make_run(cfg, sim.run, trace ? &sim.trace : nullptr);
  }, py::arg("config"), py::arg("set"), py::arg("trace"));

  m.def("_simulate_many", [](py::list configs, py::object set, int threads) {
    const int n_threads = threads_of(threads);
    std::vector<ScenarioConfig> cfgs;
    cfgs.reserve(configs.size());
    for (std::size_t i = 0; i < configs.size(); ++i) {
      try {
        cfgs.push_back(resolve_config(configs[i], set));
      } catch (const ConfigError& e) {
        throw ConfigError("configs[" + std::to_string(i) + "]: " + e.what());
      }
    }
    // The runs in groups of the lane width (compatible ones share lanes),
    // the groups over the threads: each result the one simulate gives.
    auto runs = call_released([&] {
      std::vector<ScenarioRun> out(cfgs.size());
      map_task_groups(Ranks::self(), cfgs.size(), static_cast<std::size_t>(lane_count()), n_threads,
                      [&](std::size_t first, std::size_t count) {
                        std::vector<std::unique_ptr<PreparedRun>> prepared;
                        for (std::size_t j = 0; j < count; ++j) prepared.push_back(prepare_run(cfgs[first + j]));
                        run_prepared(prepared);
                        for (std::size_t j = 0; j < count; ++j) out[first + j] = prepared[j]->run;
                        return std::vector<std::string>(count);
                      });
      return out;
    });
    std::vector<Run> result;
    for (std::size_t i = 0; i < cfgs.size(); ++i) result.push_back(make_run(cfgs[i], runs[i], nullptr));
    return result;
  }, py::arg("configs"), py::arg("set"), py::arg("threads"));

  m.def("_resolve", [](py::object config, py::object set) {
    ScenarioConfig cfg = resolve_config(config, set);
    return from_yaml(resolved_yaml(cfg));
  }, py::arg("config"), py::arg("set"));

  // The benchmark's reference (tests/bench/bench_python.py): the same run
  // timed in C++ alone, `repeats` times, each time in seconds.
  m.def("_time_simulate_cpp", [](py::object config, py::object set, int repeats) {
    const ScenarioConfig cfg = resolve_config(config, set);
    return call_released([&] {
      std::vector<double> seconds;
      for (int i = 0; i < repeats; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        const SimulatedRun sim = simulate_run(cfg, std::nullopt, {});
        seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        if (sim.run.result.status == SimStatus::invalid) break;
      }
      return seconds;
    });
  }, py::arg("config"), py::arg("set"), py::arg("repeats"));

  m.def("_keys", &keys_of, py::arg("controller"), py::arg("layout"), py::arg("stage"));
  m.def("_threads", &threads_of, py::arg("threads"));
  m.def("_lane_count", &lane_count);
}

}  // namespace raisc::python
