#pragma once
//! \file e2e_support.h
//! \brief Helpers for end-to-end tests of the executables.

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_meshes.h"

namespace lq::test {

//! \brief No file at all under `dir`: no output, no sidecar, no temporary.
::testing::AssertionResult directory_empty(const std::string& dir);
//! \brief Parse a JSON file (a sidecar). Fails the test with a message if it cannot.
nlohmann::json read_json(const std::string& path);
//! \brief A GoogleTest parameter name from a file name ("a-b.obj" -> "a_b_obj").
std::string param_name(const std::string& file);
//! \brief Makefile.pipeline of this source tree, as an absolute path.
std::string pipeline_makefile();
//! \brief The folder of the built tools (what the Makefile's BIN= takes).
std::string tool_dir();
//! \brief The whole content of a text file ("" when it cannot be read).
std::string file_text(const std::string& path);
//! \brief Run lq-normals (with `normals_flags`) and lq-field on `input`, writing STEM.normals.ply
//! and STEM.field.ply with their sidecars. \return the first failing run, else lq-field's.
CommandResult field_stage(const std::string& input, const std::string& stem, const std::string& normals_flags);
//! \brief The field stage of the bundled demo mesh (bumpy_small_2k.off) at s = 5% of its diagonal,
//! in a fresh temp_dir(tag): `stem` is "<dir>/bumpy", `run` field_stage's result.
struct DemoFieldStage {
  std::string stem;
  CommandResult run;
};
DemoFieldStage demo_field_stage(const std::string& tag);
//! \brief Run lq-param -q with `flags` on STEM.field.ply, writing STEM.<variant>.param.ply (or
//! STEM.param.ply when `variant` is empty) and its sidecar.
CommandResult param_stage(const std::string& stem, const std::string& variant, const std::string& flags = "");

//! \brief True in a sanitizer build (LQ_SANITIZE=ON): AddressSanitizer reserves terabytes of
//! address space for its shadow memory when a program starts, so no tool of that build can run
//! under an address-space limit (ulimit -v, Makefile.pipeline's MEMORY=).
bool sanitized_build();
//! \brief Shell words (for `bash -c`) that cap the memory of the commands after them at
//! `megabytes`: `ulimit -v` in a normal build; in a sanitizer build, where that cannot run,
//! ASan's own caps (no single allocation and no resident set above `megabytes`), so that the
//! guard against a huge allocation stays.
std::string memory_cap(int megabytes);
//! \brief Print, in the test's output, what a sanitizer build does not check (never silent).
void note_sanitized(const std::string& what);

}  // namespace lq::test
