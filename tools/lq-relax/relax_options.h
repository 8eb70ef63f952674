#pragma once
//! \file relax_options.h
//! \brief lq-relax's flags, each bound to its RelaxOptions member (the default --help shows is
//! the struct's) with its range checked by CLI11: a value out of range is a usage error (exit 2).

#include <CLI/CLI.hpp>

#include "lq/relax/relax_quads.h"

namespace lq::tools {

//! \brief Add the relaxation's flags to `app`. `feature_angle` is -1 unless --feature-angle is given.
void add_relax_options(CLI::App& app, relax::RelaxOptions& options, double& feature_angle);

}  // namespace lq::tools
