#include "core/config/build_info.hpp"

#include "build_info_generated.hpp"

namespace raisc {
const char* raisc_version() { return RAISC_VERSION; }
const char* raisc_git_commit() { return RAISC_GIT_COMMIT; }
}  // namespace raisc
