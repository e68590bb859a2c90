#include <lucid/version.hpp>

namespace lucid {

Version version() { return {LUCID_VERSION_MAJOR, LUCID_VERSION_MINOR, LUCID_VERSION_PATCH}; }

const char* version_string() { return LUCID_VERSION_STRING; }

}  // namespace lucid
