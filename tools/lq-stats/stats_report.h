#pragma once
//! \file stats_report.h
//! \brief lq-stats' glue between files and the metrics module: a polygon mesh from a parsed file,
//! the target edge length to score with, and the Markdown / CSV table over many candidates (the
//! JSON figures are formats::quality_json(), shared with lq-extract's sidecar).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lq/mesh/quad_mesh.h"
#include "lq/formats/read_mesh.h"
#include "lq/metrics/quality_report.h"

namespace lq::tools {

//! \brief The polygons of a file as a QuadMesh (faces of any size, file order, unreferenced
//! vertices kept and reported as isolated by the metrics).
//! \throw InputError naming the first face with an index out of range or fewer than 3 vertices,
//!   or the first used vertex with a non-finite coordinate, or an empty mesh (no faces).
QuadMesh polygon_mesh_from_soup(const formats::PolygonSoup& soup);

//! \brief One row per scored candidate: `label` and its `stats` object as formats::quality_json() wrote it.
struct TableRow {
  std::string label;
  nlohmann::json stats;
};

//! \brief Table formats of --table.
enum class TableFormat { Markdown, Csv };

//! \brief The comparison table: one row per candidate, the columns of the paper's comparisons
//! (faces, quad fraction, manifold, genus in/out, irregular vertices, edge length/s, angle
//! deviation, scaled Jacobian, Hausdorff distance).
std::string report_table(const std::vector<TableRow>& rows, TableFormat format);

}  // namespace lq::tools

namespace lq::tools {

//! \brief The target edge length s to score `candidate` with, and where it came from.
struct TargetEdgeLength {
  double s = 0;        //!< model units, > 0
  std::string source;  //!< "command line", "<file>.json", or "candidate mean edge length"
};

//! \brief A length given on the command line: model units, or a percentage ("2%").
struct LengthArg {
  double value = 0;      //!< > 0
  bool percent = false;  //!< value is in percent of the bounding-box diagonal
};
//! \brief Parse "0.02" or "2%". \throw InputError unless it is a positive finite number.
LengthArg parse_length(const std::string& arg);

//! \brief Decide s: `arg` if given ("0.02" model units, or "2%" of `input_diagonal`); else the
//! `target_edge_length` in the candidate's sidecar (X.json beside X.obj, in `parameters` or
//! `stats`); else, for a pipeline output NAME.quads.*, the one in NAME.normals.json beside it;
//! else the candidate's own mean edge length (the caller warns: edge length / s is then 1 by
//! construction).
//! \throw InputError if `arg` is not a positive number or percentage.
TargetEdgeLength target_edge_length(const std::string& arg, const std::string& candidate, double input_diagonal,
                                    const QuadMesh& mesh);

}  // namespace lq::tools
