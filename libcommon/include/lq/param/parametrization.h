#pragma once
//! \file parametrization.h
//! \brief Kept for includes written before Parametrization moved to the mesh module; include
//! "lq/mesh/parametrization.h" instead.
#include "lq/mesh/parametrization.h"
