#include "relax_options.h"

#include "cli/run_tool.h"

namespace lq::tools {

void add_relax_options(CLI::App& app, relax::RelaxOptions& options, double& feature_angle) {
  app.add_option("--max-displacement", options.max_displacement,
                 "Largest distance of a vertex from its original position, as a fraction of s; never exceeded")
      ->capture_default_str()->check(cli::non_negative());
  app.add_option("--smoothing-displacement", options.smoothing_displacement,
                 "The same bound, as a fraction of s, for vertices whose corners are all valid (shape improvement, "
                 "not untangling); the smaller of the two applies")
      ->capture_default_str()->check(cli::non_negative());
  app.add_option("--shape-iterations", options.shape_iterations,
                 "Local/global shape iterations before the sweeps: every quad's best-fitting square, then one sparse "
                 "least-squares placement of all vertices (0: sweeps only)")
      ->capture_default_str()->check(cli::non_negative());
  app.add_option("--shape-damping", options.shape_damping,
                 "Damping of the shape iterations' global step (> 0, dimensionless): larger takes shorter steps")
      ->capture_default_str()->check(cli::positive());
  app.add_option("--shape-size-weight", options.shape_size_weight,
                 "Share of the target squares' side that is s (or the sizing field) rather than the quad's own "
                 "fitted side, in [0, 1]")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  app.add_option("--newton-iterations", options.newton_iterations,
                 "Global projected Newton steps of every vertex whose quads are all valid, after the shape iterations "
                 "and before the sweeps, each with a line search under the same bounds (0: none)")
      ->capture_default_str()->check(cli::non_negative());
  app.add_option("--jacobian-polish-passes", options.jacobian_polish_passes,
                 "Passes after the sweeps over the vertices of quads below --keep-jacobian: each moves (compass search "
                 "in its tangent plane, steps of 0.1 s down to 0.005 s) to raise the smallest scaled Jacobian of its "
                 "quads, under the same bounds (0: none)")
      ->capture_default_str()->check(cli::non_negative());
  app.add_option("--max-sweeps", options.max_sweeps, "Bound on the sweeps over all vertices (0: copy the input)")
      ->capture_default_str()->check(cli::non_negative());
  app.add_option("--full-sweeps", options.full_sweeps,
                 "Sweeps over all vertices; the later sweeps (up to --max-sweeps) move only the vertices of quads below "
                 "0.2 scaled Jacobian or with a folded corner, and their neighbours")
      ->capture_default_str()->check(cli::non_negative());
  app.add_option("--over-relaxation", options.over_relaxation,
                 "Steps of vertices whose corners are all valid, away from quads below 0.2 scaled Jacobian or folded, "
                 "first try this multiple of the Newton step, then the "
                 "Newton step and its halvings (successive over-relaxation), in [1, 2); 1: plain Newton steps")
      ->capture_default_str()->check(CLI::Range(1.0, 1.999));
  app.add_option("--keep-jacobian", options.keep_jacobian,
                 "A quad's scaled Jacobian may fall to min(its input value, this), never below (dimensionless, in [-1, 1])")
      ->capture_default_str()->check(CLI::Range(-1.0, 1.0));
  app.add_option("--size-weight", options.size_weight,
                 "Weight of the size term (edges of length s) against the shape term (right angles) while untangling, >= 0")
      ->capture_default_str()->check(cli::non_negative());
  app.add_option("--smoothing-size-weight", options.smoothing_size_weight,
                 "The same weight for vertices whose corners are all valid (shape improvement, not untangling), >= 0")
      ->capture_default_str()->check(cli::non_negative());
  app.add_option("--aspect-weight", options.aspect_weight,
                 "Share of the shape term that also asks for equal edges at each corner, in [0, 1]")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  app.add_option("--deviation-share", options.deviation_share,
                 "A quad's centre may get as far from the input surface as it was, or this fraction of the largest "
                 "such distance over all input quads (dimensionless, >= 0)")
      ->capture_default_str()->check(cli::non_negative());
  app.add_option("--hausdorff-growth", options.hausdorff_growth,
                 "The distance from the input's vertices and face centroids to the quads may grow to (1 + this) times "
                 "the raw extraction's largest, never farther (dimensionless, >= 0)")
      ->capture_default_str()->check(cli::non_negative());
  app.add_option("--feature-angle", feature_angle,
                 "Input edges with a dihedral angle above this (degrees) are feature curves that vertices slide along; "
                 "180: none (default: lq-field's --feature-angle from the sidecar, else 40)")
      ->check(cli::positive())->check(CLI::Range(0.0, 180.0));
  app.add_flag("--valence-targets", options.valence_targets,
               "Corners at an interior vertex of k != 4 quads aim at 360/k degrees instead of 90");
  app.add_option("--robust-angles", options.robust_angles,
                 "> 0: while smoothing, corners pay |angle - target| (smoothed by this many radians) instead of its "
                 "square (0: off)")
      ->capture_default_str()->check(cli::non_negative());
  app.add_option("--reference-length", options.reference_length,
                 "Edge length the energy aims at, model units (default 0: s from the sidecar)")
      ->capture_default_str()->check(cli::non_negative());
}

}  // namespace lq::tools
