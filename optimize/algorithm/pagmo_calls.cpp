#include "optimize/algorithm/pagmo_calls.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace raisc {

namespace {

const PagmoCalls* load() {
  namespace fs = std::filesystem;
  std::vector<std::string> paths;
  if (const char* env = std::getenv("RAISC_PAGMO_MODULE"); env && *env) paths.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    paths.push_back((exe.parent_path() / RAISC_PAGMO_MODULE_NAME).string());
    paths.push_back((exe.parent_path() / ".." / RAISC_PAGMO_MODULE_RELDIR / RAISC_PAGMO_MODULE_NAME).string());
  }
  paths.emplace_back(RAISC_PAGMO_MODULE_INSTALLED);
  paths.emplace_back(RAISC_PAGMO_MODULE_BUILT);
  std::string tried;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const std::string& p = paths[i];
    if (std::find(paths.begin(), paths.begin() + static_cast<std::ptrdiff_t>(i), p) != paths.begin() + static_cast<std::ptrdiff_t>(i))
      continue;  // the executable in the build tree: its directory is the build tree's
    if (!fs::exists(p, ec)) {
      tried += "\n  " + p + ": no such file";
      continue;
    }
    void* h = dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      const char* why = dlerror();
      tried += "\n  " + p + ": " + (why ? why : "dlopen failed");
      continue;
    }
    using Entry = const PagmoCalls* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(h, "raisc_pagmo_calls"));
    const PagmoCalls* c = entry ? entry() : nullptr;
    if (!c || c->abi != PagmoCalls::kAbi) {
      tried += "\n  " + p + ": not this raisc's module (its interface version differs)";
      dlclose(h);
      continue;
    }
    return c;  // never closed: the calls stay valid for the process
  }
  throw std::runtime_error("the pagmo2 module " RAISC_PAGMO_MODULE_NAME
                           " (NSGA-II, Pareto fronts) could not be loaded; set RAISC_PAGMO_MODULE to its path. Tried:" +
                           tried);
}

}  // namespace

const PagmoCalls& pagmo_calls() {
  static const PagmoCalls* calls = load();  // a throw leaves it unset: the next call tries again
  return *calls;
}

}  // namespace raisc
