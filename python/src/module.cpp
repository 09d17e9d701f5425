// The extension module raisc._raisc (docs/python.md); the package's public
// names are python/raisc/__init__.py's.
#include <yaml-cpp/yaml.h>

#include "core/config/build_info.hpp"
#include "core/config/config_error.hpp"
#include "python/src/bindings.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_raisc, m) {
  m.doc() = "raisc's C++ core (the Python package raisc wraps it)";
  // raisc.ConfigError: a ValueError with exactly the CLI's message.
  static py::exception<raisc::ConfigError> config_error(m, "ConfigError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const raisc::ConfigError& e) {
      config_error(e.what());
    } catch (const YAML::Exception& e) {
      // The CLI's net under the typed YAML accessors, the same words.
      config_error(("line " + std::to_string(e.mark.line + 1) + ", column " + std::to_string(e.mark.column + 1) +
                    ": invalid value: " + e.msg).c_str());
    }
  });
  m.attr("__version__") = raisc::raisc_version();
  m.attr("git_commit") = raisc::raisc_git_commit();
  raisc::python::bind_runs(m);
  raisc::python::bind_problem(m);
  raisc::python::bind_workflows(m);
}
