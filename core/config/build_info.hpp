#pragma once
// Version and git commit of this build, recorded in every result's provenance.
namespace raisc {
const char* raisc_version();
const char* raisc_git_commit();
}  // namespace raisc
