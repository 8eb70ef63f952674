// Failure tests of the stage tools that read stage files (lq-field, lq-param, lq-extract): a
// truncated file, a missing property, a wrong schema major, another stage's file, a broken mesh
// and a bad option each give the documented exit code, a message naming the file, and no output.
#include <filesystem>
#include <algorithm>
#include <cctype>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "e2e_support.h"
#include "lq/formats/ply_data.h"
#include "lq/formats/stage_io.h"
#include "test_meshes.h"

namespace fs = std::filesystem;
using lq::test::run_command;

namespace {

std::string tool(const std::string& name) { return lq::test::tool_path(name) + " -q"; }

// One run of the first three stages on the bundled mesh, shared by every case.
std::string run_dir() {
  static const std::string dir = [] {
    const std::string d = lq::test::temp_dir("stage-fail-run");
    const std::string n = d + "/b";
    const std::string mesh = lq::test::test_data("bumpy_small_2k.off");
    const bool ok = run_command(tool("lq-normals") + " " + mesh + " -o " + n + ".normals.ply --relative-edge-length 0.1").exit_code == 0 &&
                    run_command(tool("lq-field") + " " + n + ".normals.ply -o " + n + ".field.ply").exit_code == 0 &&
                    run_command(tool("lq-param") + " " + n + ".field.ply -o " + n + ".param.ply").exit_code == 0;
    return ok ? d : std::string();
  }();
  return dir;
}

// The bytes of the run's stage file `stage` changed by `edit` (of its parsed PLY).
template <class Edit>
std::string edited(const std::string& stage, Edit edit) {
  const std::string path = run_dir() + "/b." + stage + ".ply";
  lq::formats::PlyData ply = lq::formats::parse_ply(lq::formats::read_file(path), path);
  edit(ply);
  return lq::formats::serialize_ply(ply, false);
}

void drop_property(lq::formats::PlyData& ply, const std::string& element, const std::string& name) {
  auto& props = ply.find(element)->properties;
  for (auto p = props.begin(); p != props.end(); ++p)
    if (p->name == name) {
      props.erase(p);
      return;
    }
  ADD_FAILURE() << "no property " << name;
}

void set_schema(lq::formats::PlyData& ply, const std::string& schema) {
  for (auto& c : ply.comments)
    if (c.rfind("lq_schema ", 0) == 0) c = "lq_schema " + schema;
}

struct Tool {
  std::string name, input_stage, output_name, schema;
  std::string missing_element, missing_property;  // a property the tool needs
  std::string other_stage;                        // a stage file the tool does not read
  std::string bad_option;                         // a usage error (exit 2)
};

const Tool kTools[] = {
    {"lq-field", "normals", "x.field.ply", "lq.normals", "face", "lq_nx", "param", "--solver nope"},
    {"lq-param", "field", "x.param.ply", "lq.field", "face", "lq_cross_x", "normals", "--round-per-step many"},
    {"lq-extract", "param", "x.quads.obj", "lq.param", "face", "lq_corner_uv", "field", "--max-copy-distance 5"},
};

struct Case {
  std::string name;
  int exit_code;
  std::string message;  // a piece the one-line error must hold ("" = the file name only)
  std::function<std::string(const Tool&)> input_bytes;  // empty: the tool's real input, with `option`
  bool bad_option = false;
};

const Case kCases[] = {
    {"Truncated", 3, "truncated",
     [](const Tool& t) {
       const std::string b = lq::formats::read_file(run_dir() + "/b." + t.input_stage + ".ply");
       return b.substr(0, b.size() * 3 / 5);
     }},
    {"MissingProperty", 3, "missing",
     [](const Tool& t) {
       return edited(t.input_stage, [&](auto& ply) { drop_property(ply, t.missing_element, t.missing_property); });
     }},
    {"WrongSchemaMajor", 3, "unsupported major version",
     [](const Tool& t) { return edited(t.input_stage, [&](auto& ply) { set_schema(ply, t.schema + "/2"); }); }},
    {"AnotherStagesFile", 3, "expected " + std::string("lq."),
     [](const Tool& t) { return lq::formats::read_file(run_dir() + "/b." + t.other_stage + ".ply"); }},
    {"FaceIndexOutOfRange", 3, "",
     [](const Tool& t) {
       return edited(t.input_stage, [](auto& ply) {
         for (auto& p : ply.find("face")->properties)
           if (p.name == "vertex_indices") p.values(0, 1) = double(ply.find("vertex")->count + 5);
       });
     }},
    {"BadOption", 2, "", nullptr, true},
};

// Names, not byte dumps, in test listings and failure messages.
void PrintTo(const Tool& t, std::ostream* os) { *os << t.name; }
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class StageToolFailure : public ::testing::TestWithParam<std::tuple<Tool, Case>> {};

TEST_P(StageToolFailure, ExitCodeMessageNamingTheFileAndNoOutput) {
  const auto& [t, c] = GetParam();
  ASSERT_FALSE(run_dir().empty()) << "the pipeline run the cases start from failed";
  const std::string in_dir = lq::test::temp_dir("stage-fail-in"), out_dir = lq::test::temp_dir("stage-fail-out");
  std::string input = run_dir() + "/b." + t.input_stage + ".ply";
  if (c.input_bytes) {
    input = in_dir + "/bad." + t.input_stage + ".ply";
    std::ofstream(input, std::ios::binary) << c.input_bytes(t);
  }
  const auto r = run_command(tool(t.name) + " " + input + " -o " + out_dir + "/" + t.output_name +
                             (c.bad_option ? " " + t.bad_option : ""));
  EXPECT_EQ(r.exit_code, c.exit_code) << t.name << " " << c.name << ": " << r.err;
  if (!c.bad_option)
    EXPECT_NE(r.err.find(fs::path(input).filename().string()), std::string::npos)
        << t.name << " " << c.name << ": the message must name the input: " << r.err;
  EXPECT_NE(r.err.find(c.message), std::string::npos) << t.name << " " << c.name << ": " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << t.name << " " << c.name << ": one line: " << r.err;
  EXPECT_TRUE(lq::test::directory_empty(out_dir)) << t.name << " " << c.name;
  fs::remove_all(in_dir);
  fs::remove_all(out_dir);
}

INSTANTIATE_TEST_SUITE_P(Stages, StageToolFailure, ::testing::Combine(::testing::ValuesIn(kTools), ::testing::ValuesIn(kCases)),
                         [](const auto& info) {
                           std::string tool = std::get<0>(info.param).name.substr(3);  // "field", ...
                           tool[0] = char(std::toupper(tool[0]));
                           return tool + "_" + std::get<1>(info.param).name;
                         });

}  // namespace
