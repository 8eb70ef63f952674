#pragma once
//! \file field_stats_json.h
//! \brief The `stats` of the lq.field/1 sidecar (formats/README.md lists the keys). Every member
//! of FieldStats is written here, so a new figure reaches the sidecar by being added to this one
//! function.

#include <nlohmann/json.hpp>

#include "lq/field/compute_cross_field.h"
#include "lq/mesh/mesh_types.h"

namespace lq::formats {

//! \brief FieldStats as the sidecar's `stats` object (without `singularities` and `warnings`).
nlohmann::json field_stats_json(const FieldStats& stats);

//! \brief The singular vertices as `[{vertex, index, position}]` (index in turns, position in
//! model units).
nlohmann::json singularities_json(const TriMesh& mesh, const CrossField& field);

}  // namespace lq::formats
