#include "shared/msg/dds/error.hpp"

#include <string>

namespace pecman::dds {

Error ddsError(std::string_view what, dds_return_t rc) {
  std::string m(what);
  m += ": ";
  m += dds_strretcode(rc);
  m += " (rc " + std::to_string(rc) + ")";
  return core::makeError(std::move(m));
}

}  // namespace pecman::dds
