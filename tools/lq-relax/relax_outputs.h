#pragma once
//! \file relax_outputs.h
//! \brief What lq-relax writes: the quality figures before and after, NAME.relaxed.obj, .ply and
//! the .json sidecar (lq.relax/1, formats/README.md).

#include <string>

#include "cli/run_tool.h"
#include "lq/metrics/quality_report.h"
#include "lq/relax/relax_quads.h"
#include "relax_inputs.h"

namespace lq::tools {

//! \brief The quality figures of the quads as read and as relaxed, and the time they took.
struct RelaxQuality {
  QualityReport before, after;
  double seconds = 0;
};

//! \brief Both reports against the input mesh (one closest-point tree for both).
RelaxQuality measure_quality(const RelaxInputs& in, const QuadMesh& relaxed);

//! \brief Write `output` (.obj), the .ply and the .json beside it, all or none (the sidecar first,
//! the .obj, the make target, last). `input` is the quads file as given on the command line.
void write_relax_outputs(const std::string& output, const std::string& input, bool ascii, const RelaxInputs& in,
                         const QuadMesh& relaxed, const relax::RelaxOptions& options, const relax::RelaxStats& stats,
                         const RelaxQuality& quality, cli::ToolContext& ctx);

}  // namespace lq::tools
