// The workflows from Python: the file-writing ones (tune, pareto,
// train-classifier, fit-actuator) run as the CLI's subcommands in this
// process, their options the stage kinds' keys; studies through the study
// runner; classify on arrays; tables and YAML files read back.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/classify/road_classifier.hpp"
#include "core/config/config_error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/csv_reader.hpp"
#include "core/io/input_file.hpp"
#include "studies/cli/commands.hpp"
#include "studies/runner/stage_kinds.hpp"
#include "studies/runner/study_runner.hpp"
#include "studies/runner/study_spec.hpp"
#include "studies/workflow/fit_workflow.hpp"
#include "python/src/bindings.hpp"

namespace raisc::python {

namespace {

/// The flags of a workflow's keyword options: each keyword is a key of the
/// stage kind's section (raisc.keys(stage=KIND)), given as its CLI flag.
std::vector<std::string> workflow_args(const std::string& kind, py::dict options) {
  const StageKind* k = find_stage_kind(kind);
  if (!k || k->section.empty()) throw ConfigError("no workflow '" + kind + "'");
  StudyStage st;
  FieldRegistry reg;
  k->describe(st, reg);
  std::vector<std::string> args;
  for (auto kv : options) {
    const std::string key = kv.first.cast<std::string>();
    if (kv.second.is_none()) continue;  // the default
    const Field* f = reg.find(key);
    if (!f) {
      const std::string near = reg.nearest(key);
      throw ConfigError(key + ": unknown option of " + kind + (near.empty() ? "" : " (did you mean " + near + "?)") +
                        "; raisc.keys(stage='" + kind + "') lists them");
    }
    args.push_back(cli_flag(*f));
    args.push_back(flag_text(kv.second, key));
  }
  return args;
}

std::vector<double> as_vector(py::handle a, const std::string& name) {
  py::array_t<double, py::array::c_style | py::array::forcecast> v;
  try {
    v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  } catch (const py::error_already_set&) {
  }
  if (!v || v.ndim() != 1)
    throw ConfigError(name + ": expected a one-dimensional array of numbers");
  return std::vector<double>(v.data(), v.data() + v.size());
}

/// A table raisc wrote, as text: a row with another number of fields than
/// the header is an error naming its line (a table cut short).
TextCsv read_table_text(const std::string& path) {
  TextCsv csv = read_text_csv(path);
  for (std::size_t r = 0; r < csv.rows.size(); ++r)  // a table raisc wrote has every field of every row
    if (csv.rows[r].size() != csv.header.size())
      throw ConfigError(path + ":" + std::to_string(csv.line_of_row[r]) + ": " + std::to_string(csv.rows[r].size()) +
                        " fields, the header has " + std::to_string(csv.header.size()) + " (a row cut short or damaged)");
  return csv;
}

/// The same table by column: each a float array when every field is a
/// number or empty (NaN), else a list of text.
py::dict read_columns(const std::string& path) {
  const TextCsv csv = read_table_text(path);
  py::dict out;
  for (std::size_t c = 0; c < csv.header.size(); ++c) {
    std::vector<double> numbers(csv.rows.size());
    bool numeric = true;
    for (std::size_t r = 0; r < csv.rows.size() && numeric; ++r) {
      const std::string f = c < csv.rows[r].size() ? csv.rows[r][c] : std::string();
      if (f.empty()) numbers[r] = std::nan("");
      else numeric = parse_csv_number(f, numbers[r]);
    }
    if (numeric) {
      out[py::str(csv.header[c])] = py::array_t<double>(numbers.size(), numbers.data());
    } else {
      py::list texts;
      for (const auto& row : csv.rows) texts.append(c < row.size() ? row[c] : std::string());
      out[py::str(csv.header[c])] = texts;
    }
  }
  return out;
}

py::dict classify(py::object signal, py::object body, double rate_hz, py::object speed_kmh, py::object model_path,
                  py::object model_text, py::object method, py::object config, py::object set) {
  const bool have_model = !model_path.is_none() || !model_text.is_none();
  if (have_model == !method.is_none()) throw ConfigError("classify: give exactly one of model=FILE and method='iso_psd'");
  if (!(std::isfinite(rate_hz) && rate_hz > 0)) throw ConfigError("rate_hz: must be a finite number > 0 Hz");
  double speed = std::nan("");  // [m/s]
  if (!speed_kmh.is_none()) {
    const double v = speed_kmh.cast<double>();
    if (!(v > 0 && v <= 300)) throw ConfigError("speed_kmh=" + py::repr(speed_kmh).cast<std::string>() + ": must lie in (0, 300] km/h");
    speed = v / 3.6;
  }
  ClassifierModel m;
  if (have_model) {
    if (!config.is_none() || !set.is_none())
      throw ConfigError("classify: config and set are for method='iso_psd' (a model file holds its vehicle)");
    m = model_path.is_none() ? classifier_from_yaml(YAML::Load(model_text.cast<std::string>()), "model")
                             : load_classifier(model_path.cast<std::string>());
  } else {
    if (method.cast<std::string>() != "iso_psd") throw ConfigError("method=" + method.cast<std::string>() + ": must be iso_psd");
    const ScenarioConfig c = resolve_config(config, set);
    const VehicleParams q = c.vehicle.corner_car(0);  // a half or full car's classifier reads its front corner
    m = iso_psd_model(q.sprung_mass, q.unsprung_mass, q.tire_stiffness);
  }
  const bool iso = m.method == "iso_psd";
  const std::vector<double> x = as_vector(signal, "signal");
  std::vector<double> b;
  if (iso || !body.is_none()) {
    if (body.is_none()) throw ConfigError("body: method iso_psd needs the body acceleration too (body=array, m/s^2)");
    b = as_vector(body, "body");
    if (b.size() != x.size())
      throw ConfigError("body: " + std::to_string(b.size()) + " samples, the signal has " + std::to_string(x.size()));
  }
  for (const std::vector<double>* v : {&x, static_cast<const std::vector<double>*>(&b)})
    for (std::size_t i = 0; i < v->size(); ++i)
      if (!std::isfinite((*v)[i]))
        throw ConfigError(std::string(v == &x ? "signal" : "body") + "[" + std::to_string(i) + "]: must be a finite number");
  if (rate_hz < m.rate * (1 - 1e-6))
    throw ConfigError("rate_hz=" + py::repr(py::float_(rate_hz)).cast<std::string>() + ": below the classifier's " +
                      py::repr(py::float_(m.rate)).cast<std::string>() + " Hz");
  if (x.size() < 2 || static_cast<int>((static_cast<double>(x.size()) - 1) / rate_hz * m.rate) + 1 < m.frame_samples())
    throw ConfigError("signal: " + std::to_string(x.size()) + " samples at " + py::repr(py::float_(rate_hz)).cast<std::string>() +
                      " Hz are shorter than one frame");
  if (m.needs_speed() && !(speed > 0))
    throw ConfigError(std::string("speed_kmh: method ") + m.method + (iso ? "" : " with speed-scaled features") +
                      " needs the vehicle speed");
  const bool body_signal = !iso && m.signal == "body_acc";  // the signal given is the body's
  const auto frames = call_released([&] {
    const std::vector<double> none;
    const ClassifierInput in = preprocess_input(body_signal ? none : x, body_signal ? x : b, rate_hz, speed, m);
    return classify_frames(m, in);
  });
  const std::size_t n = frames.size(), K = m.class_names.size();
  std::vector<double> t(n);
  std::vector<std::vector<double>> p(K, std::vector<double>(n, std::nan("")));
  py::list cls, status, reason;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& f = frames[i];
    t[i] = f.t;
    cls.append(f.has_output() ? m.class_names[static_cast<std::size_t>(f.cls)] : std::string());
    if (f.has_output())
      for (std::size_t k = 0; k < K; ++k) p[k][i] = f.probabilities[k];
    status.append(frame_status_name(f.status));
    reason.append(f.reason);
  }
  py::dict out;
  out["t_s"] = py::array_t<double>(n, t.data());
  out["class"] = cls;
  for (std::size_t k = 0; k < K; ++k) out[py::str("p_" + m.class_names[k])] = py::array_t<double>(n, p[k].data());
  out["status"] = status;
  out["reason"] = reason;
  return out;
}

}  // namespace

void bind_workflows(py::module_& m) {
  m.def("_workflow_args", &workflow_args, py::arg("kind"), py::arg("options"));
  m.def("_run_command", [](std::vector<std::string> args) {
    return call_released([&] { return cli::run_in_process(args); });
  }, py::arg("args"));

  m.def("_write_resolved_config", [](py::object config, py::object set, const std::string& controller, const std::string& path) {
    ScenarioConfig cfg = resolve_config(config, set, controller);
    YAML::Emitter em;
    em << resolved_yaml(cfg);
    write_file_atomically(path, [&](std::ostream& o) { o << em.c_str() << "\n"; });
    return py::make_tuple(cfg.controller.type, cfg.simulation.duration);
  }, py::arg("config"), py::arg("set"), py::arg("controller"), py::arg("path"));

  m.def("_write_bench_record", [](py::object time, py::object valve, py::object velocity, py::object force, py::object config,
                                  py::object set, const std::string& path) {
    const ScenarioConfig cfg = resolve_config(config, set);
    BenchRecord r;
    r.t = as_vector(time, "time");
    r.u = as_vector(valve, "valve");
    r.v = as_vector(velocity, "velocity");
    r.f = as_vector(force, "force");
    const char* names[] = {"time", "valve", "velocity", "force"};
    const std::string arg[] = {"time_s", "valve_command_m", "piston_velocity_m_s", "force_N"};
    check_bench_record(r, cfg.actuator, "the record", [&](std::size_t i, const std::string& column) {
      std::string a = column;
      for (int k = 0; k < 4; ++k)
        if (arg[k] == column) a = names[k];
      return a + "[" + std::to_string(i) + "]";
    }, r.f);
    write_file_atomically(path, [&](std::ostream& o) { o << bench_csv_text(r); });
  }, py::arg("time"), py::arg("valve"), py::arg("velocity"), py::arg("force"), py::arg("config"), py::arg("set"), py::arg("path"));

  m.def("_run_study", [](const std::string& path, py::object out, py::object profile, int threads, bool resume, bool force,
                         py::object only) {
    checked_threads(threads);
    const StudySpec s = load_study(path, profile.is_none() ? std::string() : profile.cast<std::string>());
    StudyRunOptions ro;
    ro.out_dir = out.is_none() ? std::string() : py::str(py::module_::import("os").attr("fspath")(out)).cast<std::string>();
    ro.threads = threads;
    ro.resume = resume;
    ro.force = force;
    if (!only.is_none()) ro.only = stages_with_needs(s, only.cast<std::vector<std::string>>());
    const StudyOutcome r = call_released([&] { return run_study(s, ro); });
    py::list stages;
    for (const auto& st : r.stages) {
      py::dict d;
      d["name"] = st.name;
      d["kind"] = st.kind;
      d["cached"] = st.cached;
      d["skipped"] = st.skipped;
      d["cases"] = st.cases;
      d["failed"] = st.failed;
      d["resumed"] = st.resumed;
      d["files"] = st.files;
      d["wall_s"] = st.wall_s;
      stages.append(d);
    }
    return py::make_tuple(s.name, ro.out_dir.empty() ? "results/" + s.name : ro.out_dir, stages, r.any_failed);
  }, py::arg("path"), py::arg("out"), py::arg("profile"), py::arg("threads"), py::arg("resume"), py::arg("force"),
     py::arg("only"));

  m.def("_classify", &classify, py::arg("signal"), py::arg("body"), py::arg("rate_hz"), py::arg("speed_kmh"),
        py::arg("model_path"), py::arg("model_text"), py::arg("method"), py::arg("config"), py::arg("set"));

  m.def("_study_plan", [](const std::string& path, py::object profile) {
    return describe_study_plan(load_study(path, profile.is_none() ? std::string() : profile.cast<std::string>()));
  }, py::arg("path"), py::arg("profile"));
  m.def("_study_needs", [](const std::string& path, py::object profile) {
    py::dict out;  // stage name -> the stages it needs (its own and those its inputs imply)
    for (const auto& st : load_study(path, profile.is_none() ? std::string() : profile.cast<std::string>()).stages)
      out[py::str(st.name)] = st.needs;
    return out;
  }, py::arg("path"), py::arg("profile"));
  m.def("_read_columns", &read_columns, py::arg("path"));
  m.def("_read_text", [](const std::string& path) {
    TextCsv csv = read_table_text(path);
    return py::make_tuple(std::move(csv.header), std::move(csv.rows));
  }, py::arg("path"));
  m.def("_load_yaml", [](const std::string& path) {
    try {
      return from_yaml(YAML::LoadFile(path));
    } catch (const YAML::BadFile&) {
      throw ConfigError(path + ": cannot be read");
    } catch (const YAML::Exception& e) {
      throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) + ": " + e.msg);
    }
  }, py::arg("path"));
  m.def("_parse_yaml", [](const std::string& text) { return from_yaml(YAML::Load(text)); }, py::arg("text"));
}

}  // namespace raisc::python
