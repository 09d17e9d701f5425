#include "core/io/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include "core/config/config_error.hpp"

namespace raisc {

std::string last_os_error() { return std::strerror(errno); }

std::string read_input_file(const std::string& path, std::size_t max_bytes) {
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
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.gcount() != static_cast<std::streamsize>(text.size()))
    throw ConfigError(path + ": read failed: " + last_os_error());
  return text;
}

}  // namespace raisc
