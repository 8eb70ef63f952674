#pragma once
//! \file param_stats_json.h
//! \brief The `stats` of the lq.param/1 sidecar (formats/README.md lists the keys). Every member
//! of ParamStats and of its RepairStats is written here, so a new figure reaches the sidecar by
//! being added to this one function.

#include <nlohmann/json.hpp>

#include "lq/param/compute_parametrization.h"

namespace lq::formats {

//! \brief ParamStats as the sidecar's `stats` object; the repair's figures get the prefix `repair_`.
nlohmann::json param_stats_json(const ParamStats& stats);

}  // namespace lq::formats
