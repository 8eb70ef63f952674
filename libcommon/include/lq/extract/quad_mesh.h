#pragma once
//! \file quad_mesh.h
//! \brief Kept for includes written before QuadMesh moved to the mesh module; include
//! "lq/mesh/quad_mesh.h" instead.
#include "lq/mesh/quad_mesh.h"
