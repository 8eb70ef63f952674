#pragma once
//! \file normals_stats_json.h
//! \brief The `stats` of the lq.normals/1 sidecar: the input mesh's report and the filter's
//! figures (formats/README.md lists the keys). Every member of both structs is written here, so a
//! new figure reaches the sidecar by being added to this one function.

#include <nlohmann/json.hpp>

#include "lq/formats/read_mesh.h"
#include "lq/normals/filter_normals.h"

namespace lq::formats {

//! \brief The read report (how the input file became the mesh) as `stats.input_report`.
nlohmann::json read_report_json(const ReadReport& report);

//! \brief The whole `stats` object of the normals sidecar.
//! \param[in] bbox_diagonal of the input mesh, model units.
nlohmann::json normals_stats_json(const InputMesh& input, double bbox_diagonal, const NormalFilterStats& stats);

}  // namespace lq::formats
