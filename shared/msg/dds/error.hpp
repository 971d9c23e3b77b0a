// Cyclone return codes -> core::Error with the entity/topic that failed.
#pragma once

#include <dds/dds.h>

#include <string_view>

#include "shared/core/result.hpp"

namespace pecman::dds {

using core::Error;
using core::Result;

/// "<what>: <Cyclone's text for rc> (rc <n>)", e.g.
/// "dds_create_reader(rt/robot1/scan): Inconsistent policy (rc -7)".
Error ddsError(std::string_view what, dds_return_t rc);

}  // namespace pecman::dds
