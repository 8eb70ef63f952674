#pragma once
//! \file view_page.h
//! \brief lq-view's page builder: reads the stage files of one run and writes one self-contained
//! HTML page (three.js, OrbitControls, the viewer script and the data inlined) that shows the
//! input mesh, the filtered normals (paper §3), the cross field with its singularities (§4), the
//! parametrization as a checkerboard with flipped triangles marked (§5) and the quad mesh with its
//! irregular vertices marked (§6). Every layer is optional; the page shows what it was given.
//!
//! Binary data travel as base64 of little-endian typed arrays (Float32 positions and vectors,
//! Uint32 indices, Int8/Uint8 flags) inside one JSON object, so the page grows with the binary size of the data, not with its text.
//! The page exposes `window.lqViewer = {layers: {NAME: {loaded, count, ...}}, ready, error}` and
//! mirrors it as JSON in `<pre id="lq-state">` (for `chromium --dump-dom`); the counts are what
//! the page itself decoded and built, not numbers copied from here.

#include <string>

#include "lq/util/progress.h"

namespace lq::view {

//! \brief The files of one page. An empty path means "layer absent"; at least one is needed.
struct ViewInputs {
  std::string input;    //!< input triangle mesh (.obj .ply .off .stl, read as lq-normals reads it) or any stage .ply
  std::string normals;  //!< NAME.normals.ply (schema lq.normals/1)
  std::string field;    //!< NAME.field.ply (schema lq.field/1)
  std::string param;    //!< NAME.param.ply (schema lq.param/1)
  std::string quads;    //!< NAME.quads.obj or NAME.quads.ply: any polygon mesh
  std::string title;    //!< page title; default: the first file's name
  //! At most this many normal and cross glyphs are drawn (faces are subsampled with a constant
  //! stride beyond it, so a 100k-face scan stays responsive). Default 30000.
  int max_glyphs = 30000;
};

//! \brief The JavaScript the page inlines, read from the three npm package.
struct ViewAssets {
  std::string dir;             //!< the package folder (…/node_modules/three)
  std::string three_core;      //!< build/three.core.js
  std::string three_module;    //!< build/three.module.js (imports ./three.core.js)
  std::string orbit_controls;  //!< examples/jsm/controls/OrbitControls.js (imports 'three')
};

//! \brief Find the three npm package: `explicit_dir` if given, else $LQ_THREE_DIR, else the
//! compile definition LQ_THREE_DIR, else scripts/viewer/node_modules/three above the executable
//! (so build*/bin/lq-view finds the checkout's copy).
//! \param[in] explicit_dir the --three-dir flag ("" if not given).
//! \throw InputError naming every place looked at and the command that installs it.
std::string find_three_dir(const std::string& explicit_dir);

//! \brief Read the three.js files and check they have the layout the page loader rewrites
//! (three.module.js importing './three.core.js', OrbitControls importing 'three').
//! \throw IoError(Read) if a file is missing; InputError if the layout differs (another version).
ViewAssets load_assets(const std::string& three_dir);

//! \brief Read the layers and build the page.
//! \param[in] in the files; \param[in] assets from load_assets().
//! \param[in] warn receives warnings (e.g. a stage file without sidecar).
//! \param[out] current_file the file being read, for error messages.
//! \return the HTML text.
//! \throw InputError if no layer is given, a file is not of its schema, a property is missing, or
//!   the stage files do not share one mesh (vertex/face counts and triangles must be equal).
//! \throw IoError(Read) if a file cannot be read.
std::string view_page(const ViewInputs& in, const ViewAssets& assets, const WarningSink& warn,
                      std::string& current_file);

}  // namespace lq::view
