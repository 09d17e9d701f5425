#include "core/io/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <vector>
#include <sys/stat.h>

#include "core/config/config_error.hpp"

namespace raisc {

std::string last_os_error() { return std::strerror(errno); }

namespace {
std::mutex overlay_lock;
std::map<std::string, std::string>& overlay() {
  static std::map<std::string, std::string> m;
  return m;
}
}  // namespace

void set_input_overlay(const std::string& path, std::string bytes) {
  std::lock_guard<std::mutex> g(overlay_lock);
  overlay()[path] = std::move(bytes);
}

void clear_input_overlay() {
  std::lock_guard<std::mutex> g(overlay_lock);
  overlay().clear();
}

std::string read_input_file(const std::string& path, std::size_t max_bytes) {
  {
    std::lock_guard<std::mutex> g(overlay_lock);
    if (const auto it = overlay().find(path); it != overlay().end()) {
      if (it->second.size() > max_bytes)
        throw ConfigError(path + ": " + std::to_string(it->second.size()) + " bytes, more than the " +
                          std::to_string(max_bytes) + " bytes allowed for this kind of input");
      return it->second;
    }
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw ConfigError(path + ": cannot open file for reading: " + last_os_error());
  if (S_ISDIR(st.st_mode)) throw ConfigError(path + ": is a directory, expected a file");
  if (!S_ISREG(st.st_mode)) throw ConfigError(path + ": is not a regular file");
  if (static_cast<unsigned long long>(st.st_size) > max_bytes) {
    std::ostringstream os;
    os << path << ": " << st.st_size << " bytes, more than the " << max_bytes
       << " bytes allowed for this kind of input ('raisc limits' lists the limits)";
    throw ConfigError(os.str());
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open file for reading: " + last_os_error());
  // Read to the end, not st_size bytes: a file of /proc says 0 and has text.
  std::string text;
  std::vector<char> buf(1 << 16);
  while (in.read(buf.data(), static_cast<std::streamsize>(buf.size())) || in.gcount() > 0) {
    text.append(buf.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)
      throw ConfigError(path + ": more than the " + std::to_string(max_bytes) +
                        " bytes allowed for this kind of input ('raisc limits' lists the limits)");
  }
  if (in.bad()) throw ConfigError(path + ": read failed: " + last_os_error());
  return text;
}

}  // namespace raisc
