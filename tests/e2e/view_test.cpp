// End-to-end tests of lq-view and scripts/render-png: stage files of a generated cube with known
// layer contents, the page opened in real headless Chromium (Debian's), its reported layer counts
// compared with what was written, and its screenshot checked for content.
//
// Known answers of the cube [0,1]^3 with 4x4 squares per side (each split into 2 triangles):
// 192 triangles, 98 vertices; the axis-aligned cross field has one +1/4 singularity at each of the
// 8 corners (index sum 2 = χ); the quad mesh has 96 quads and 8 valence-3 vertices.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "lq/formats/stage_io.h"
#include "lq/mesh/face_geometry.h"
#include "e2e_support.h"
#include "test_meshes.h"

namespace fs = std::filesystem;
using lq::formats::Element;
using lq::formats::PlyType;
using lq::test::run_command;

namespace {

constexpr int kN = 4;  // squares per cube side
constexpr int kFaces = 12 * kN * kN, kVertices = 6 * kN * kN + 2, kQuads = 6 * kN * kN, kFlipped = 3;

std::string tool() { return lq::test::tool_path("lq-view"); }
std::string scripts() { return fs::path(LQ_TEST_DATA).parent_path().parent_path().string() + "/scripts"; }

// The axis most normal to n (0,1,2), and the cross / uv axes of that cube side.
int normal_axis(const Eigen::Vector3d& n) {
  int a = 0;
  n.cwiseAbs().maxCoeff(&a);
  return a;
}

nlohmann::json sidecar(const std::string& schema, const nlohmann::json& stats) {
  nlohmann::json s = lq::formats::new_sidecar(schema, "view_test", {"view_test"}, nlohmann::json::object());
  s["stats"] = stats;
  return s;
}

// Writes cube.normals.ply, cube.field.ply, cube.param.ply (with sidecars) and cube.quads.obj.
void write_cube_run(const std::string& dir, int n = kN) {
  const lq::TriMesh mesh = lq::test::make_cube(n);
  const Eigen::MatrixX3d N = lq::face_normals(mesh);
  const Eigen::Index F = N.rows();

  lq::formats::StageFile normals("lq.normals/1", mesh);
  normals.add_columns(Element::Face, {"lq_nx", "lq_ny", "lq_nz"}, N, PlyType::Float64);
  lq::formats::write_stage(dir + "/cube.normals.ply", normals, sidecar("lq.normals/1", {{"faces", F}}), false);

  // Cross w0 along the next axis after the normal's: smooth on each side, +1/4 at the corners.
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(F, 3);
  for (Eigen::Index f = 0; f < F; ++f) X(f, (normal_axis(N.row(f)) + 1) % 3) = 1;
  Eigen::VectorXd index = Eigen::VectorXd::Zero(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    bool corner = true;
    for (int k = 0; k < 3; ++k) corner = corner && (std::abs(p[k]) < 1e-12 || std::abs(p[k] - 1) < 1e-12);
    if (corner) index(v.idx()) = 1;
  }
  lq::formats::StageFile field("lq.field/1", mesh);
  field.add_columns(Element::Face, {"lq_nx", "lq_ny", "lq_nz"}, N, PlyType::Float64);
  field.add_columns(Element::Face, {"lq_cross_x", "lq_cross_y", "lq_cross_z"}, X, PlyType::Float64);
  field.add_columns(Element::Vertex, {"lq_index"}, index, PlyType::Int8);
  field.set_edges(lq::formats::edge_vertex_pairs(mesh));  // lq.field/1 keeps a jump per edge
  field.add_columns(Element::Edge, {"lq_period_jump"}, Eigen::VectorXd::Zero(Eigen::Index(mesh.n_edges())),
                    PlyType::Int8);
  lq::formats::write_stage(dir + "/cube.field.ply", field, sidecar("lq.field/1", {{"singularities", 8}}), false);

  // uv: the side's two other coordinates in grid units (one unit = one quad); seams on the 12
  // cube edges, where neighbouring sides use different axes.
  Eigen::MatrixXd uv(F, 6);
  Eigen::VectorXd flipped = Eigen::VectorXd::Zero(F);
  for (auto f : mesh.faces()) {
    const int a = normal_axis(N.row(f.idx()));
    int c = 0;
    for (auto v : mesh.fv_range(f)) {
      const auto p = mesh.point(v);
      uv(f.idx(), 2 * c) = n * p[(a + 1) % 3];
      uv(f.idx(), 2 * c + 1) = n * p[(a + 2) % 3];
      ++c;
    }
  }
  // Three faces of the +z side (the one the default camera looks at) are marked flipped.
  for (Eigen::Index f = 0, marked = 0; f < F && marked < kFlipped; ++f)
    if (N(f, 2) > 0.5) flipped(f) = 1, ++marked;
  const Eigen::MatrixX2i E = lq::formats::edge_vertex_pairs(mesh);
  Eigen::VectorXd seam(E.rows());
  for (auto e : mesh.edges()) {
    const auto h = mesh.halfedge_handle(e, 0);
    seam(e.idx()) = normal_axis(N.row(mesh.face_handle(h).idx())) !=
                    normal_axis(N.row(mesh.face_handle(mesh.opposite_halfedge_handle(h)).idx()));
  }
  lq::formats::StageFile param("lq.param/1", mesh);
  param.add_list(Element::Face, "lq_corner_uv", uv, PlyType::Float64);
  param.add_columns(Element::Face, {"lq_flipped"}, flipped, PlyType::UInt8);
  param.set_edges(E);
  param.add_columns(Element::Edge, {"lq_seam"}, seam, PlyType::UInt8);
  lq::formats::write_stage(dir + "/cube.param.ply", param, sidecar("lq.param/1", {{"flipped", 3}}), false);

  // The quad cube: grid points of the cube surface, shared between sides.
  std::map<std::array<int, 3>, int> id;
  std::ostringstream obj;
  auto vertex = [&](std::array<int, 3> g) {
    auto [it, added] = id.emplace(g, int(id.size()) + 1);
    if (added) obj << "v " << double(g[0]) / n << " " << double(g[1]) / n << " " << double(g[2]) / n << "\n";
    return it->second;
  };
  std::ostringstream faces;
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          int c[4];
          const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
          for (int k = 0; k < 4; ++k) {
            std::array<int, 3> g{};
            g[a] = side * n;
            g[(a + 1) % 3] = i + di[k];
            g[(a + 2) % 3] = j + dj[k];
            c[k] = vertex(g);
          }
          if (side) faces << "f " << c[0] << " " << c[1] << " " << c[2] << " " << c[3] << "\n";
          else faces << "f " << c[3] << " " << c[2] << " " << c[1] << " " << c[0] << "\n";
        }
  std::ofstream(dir + "/cube.quads.obj") << obj.str() << faces.str();
}

bool chromium_present() { return run_command("command -v chromium").exit_code == 0; }

// Width, height, distinct colours and the fraction of non-white pixels per column band.
nlohmann::json png_stats(const std::string& png, int bands) {
  const auto r = run_command("python3 " + scripts() + "/viewer/png_stats.py " + png + " --bands " +
                             std::to_string(bands));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out, nullptr, false);
}

std::string all_layers(const std::string& dir) {
  return " --normals " + dir + "/cube.normals.ply --field " + dir + "/cube.field.ply --param " + dir +
         "/cube.param.ply --quads " + dir + "/cube.quads.obj";
}

TEST(LqView, HelpNamesEveryLayerAndExitsZero) {
  const auto r = run_command(tool() + " --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* flag : {"--input", "--normals", "--field", "--param", "--quads", "--three-dir", "--max-glyphs",
                           "Exit status"})
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag << " missing from --help";
}

TEST(LqView, RefusesBadInputWithoutWritingAnything) {
  const std::string dir = lq::test::temp_dir("view-bad"), out = lq::test::temp_dir("view-bad-out");
  write_cube_run(dir);
  const std::string other = lq::test::temp_dir("view-other");
  write_cube_run(other, 3);
  struct Case {
    std::string args, message;
    int code;
  } cases[] = {
      {"", "nothing to show", 3},
      {" --field " + other + "/cube.field.ply --normals " + dir + "/cube.normals.ply", "cube.normals.ply", 3},
      {" --field " + dir + "/cube.normals.ply", "lq.field", 3},
      {" --normals " + dir + "/missing.normals.ply", "missing.normals.ply", 3},
      {" --quads " + dir + "/cube.quads.obj --three-dir " + dir, "three", 3},
      {" --normals " + dir + "/cube.normals.ply --max-glyphs 0", "--max-glyphs", 3},
  };
  for (const auto& c : cases) {
    const auto r = run_command(tool() + c.args + " -o " + out + "/page.html");
    EXPECT_EQ(r.exit_code, c.code) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": stderr lacks '" << c.message << "': " << r.err;
    EXPECT_TRUE(lq::test::directory_empty(out)) << c.args;
  }
}

TEST(LqView, PageInlinesEverythingAndStaysSmall) {
  const std::string dir = lq::test::temp_dir("view-page");
  write_cube_run(dir);
  const auto r = run_command(tool() + " -q" + all_layers(dir) + " -o " + dir + "/page.html");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = lq::formats::read_file(dir + "/page.html");
  for (const char* id : {"id=\"lq-data\"", "id=\"lq-three-core\"", "id=\"lq-three-module\"", "id=\"lq-orbit-controls\"",
                         "OrbitControls", "window.lqViewer"})
    EXPECT_NE(page.find(id), std::string::npos) << id;
  // Self-contained: no script or stylesheet is fetched from anywhere.
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  // three.js is ~2.1 MB; the cube's data must add little.
  EXPECT_LT(page.size(), 2.4e6) << "page of a 192-face cube is " << page.size() << " bytes";
}

TEST(LqView, HeadlessChromiumLoadsEveryLayerWithTheRightCounts) {
  ASSERT_TRUE(chromium_present()) << "chromium not found: the viewer test needs Debian's chromium; run "
                                     "scripts/install-viewer-deps (scripts/install-deps installs it too)";
  const std::string dir = lq::test::temp_dir("view-chromium");
  write_cube_run(dir);
  const auto r = run_command(tool() + " -q" + all_layers(dir) + " -o " + dir + "/cube.view.html");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const std::string png = dir + "/cube.png", state_path = dir + "/state.json";
  const auto shot = run_command(scripts() + "/render-png " + dir + "/cube.view.html " + png +
                                " --split --layer input --layer normals --layer field --layer param --layer quads"
                                " --size 900x600 --state " + state_path);
  ASSERT_EQ(shot.exit_code, 0) << shot.err;
  const nlohmann::json state = lq::test::read_json(state_path);
  ASSERT_TRUE(state["ready"].get<bool>()) << state.dump();
  EXPECT_TRUE(state["error"].is_null()) << state.dump();
  const auto& L = state["layers"];
  for (const char* name : {"input", "normals", "field", "param", "quads"})
    EXPECT_TRUE(L[name]["loaded"].get<bool>()) << name << " not loaded: " << state.dump();
  EXPECT_EQ(L["input"]["count"], kFaces);
  EXPECT_EQ(L["input"]["vertices"], kVertices);
  EXPECT_EQ(L["normals"]["count"], kFaces);
  EXPECT_EQ(L["normals"]["shown"], kFaces);
  EXPECT_EQ(L["field"]["count"], kFaces);
  EXPECT_EQ(L["field"]["singularities"], 8);
  EXPECT_EQ(L["field"]["by_index"]["1"], 8) << L["field"].dump();
  EXPECT_EQ(L["field"]["index_sum"], 8) << "quarters: 8/4 = 2 = χ of the cube";
  EXPECT_EQ(L["param"]["count"], kFaces);
  EXPECT_EQ(L["param"]["flipped"], kFlipped);
  EXPECT_EQ(L["param"]["seams"], 12 * kN) << "the cube's 12 edges, 4 mesh edges each";
  EXPECT_EQ(L["quads"]["count"], kQuads);
  EXPECT_EQ(L["quads"]["quads"], kQuads);
  EXPECT_EQ(L["quads"]["vertices"], kVertices);
  EXPECT_EQ(L["quads"]["irregular"], 8);
  EXPECT_EQ(L["quads"]["valence"]["3"], 8) << L["quads"].dump();
  EXPECT_EQ(L["quads"]["valence"]["4"], kVertices - 8);
  EXPECT_EQ(L["quads"]["boundary_edges"], 0);
  EXPECT_EQ(state["viewports"], 3) << "side by side: input+normals+field | param | quads";

  // Not blank: each of the three columns shows the model (many colours, a good share of non-white).
  const nlohmann::json s = png_stats(png, 3);
  ASSERT_TRUE(s.is_object()) << "png_stats output is not JSON";
  EXPECT_EQ(s["width"], 900);
  EXPECT_EQ(s["height"], 600);
  EXPECT_GT(s["colours"].get<int>(), 200) << s.dump();
  for (int b = 0; b < 3; ++b) {
    EXPECT_GT(s["bands"][b]["non_white"].get<double>(), 0.08) << "column " << b << " looks blank: " << s.dump();
    EXPECT_GT(s["bands"][b]["colours"].get<int>(), 50) << "column " << b << ": " << s.dump();
  }
  // The flipped triangles are red in the checkerboard column, and nothing else is red there or
  // in the other columns (all singularities are +1/4: blue).
  EXPECT_GT(s["bands"][1]["red"].get<int>(), 100) << "flipped triangles not drawn red: " << s.dump();
  EXPECT_EQ(s["bands"][0]["red"].get<int>(), 0) << s.dump();
  EXPECT_EQ(s["bands"][2]["red"].get<int>(), 0) << s.dump();
}

TEST(LqView, SubsamplesGlyphsAndShowsOneLayerAlone) {
  ASSERT_TRUE(chromium_present()) << "chromium not found: run scripts/install-viewer-deps";
  const std::string dir = lq::test::temp_dir("view-glyphs");
  write_cube_run(dir);
  // --input as a plain mesh file: the normals stage file doubles as one (it carries the mesh).
  const auto r = run_command(tool() + " -q --input " + dir + "/cube.normals.ply --normals " + dir +
                             "/cube.normals.ply --field " + dir + "/cube.field.ply --max-glyphs 50 -o " + dir +
                             "/glyphs.html");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto shot = run_command(scripts() + "/render-png " + dir + "/glyphs.html " + dir +
                                "/field.png --layer field --size 600x450 --state " + dir + "/state.json");
  ASSERT_EQ(shot.exit_code, 0) << shot.err;
  const nlohmann::json state = lq::test::read_json(dir + "/state.json");
  ASSERT_TRUE(state["ready"].get<bool>()) << state.dump();
  // 192 faces, at most 50 glyphs: stride ceil(192/50) = 4, so 48 glyphs.
  EXPECT_EQ(state["layers"]["normals"]["shown"], 48);
  EXPECT_EQ(state["layers"]["field"]["shown"], 48);
  EXPECT_EQ(state["layers"]["param"]["loaded"], false);
  EXPECT_EQ(state["layers"]["quads"]["loaded"], false);
  EXPECT_EQ(state["visible"], nlohmann::json({"input", "field"})) << "a glyph layer alone gets the surface beneath";
  const nlohmann::json s = png_stats(dir + "/field.png", 1);
  ASSERT_TRUE(s.is_object());
  EXPECT_EQ(s["width"], 600);
  EXPECT_GT(s["bands"][0]["non_white"].get<double>(), 0.08) << s.dump();
  // The +1/4 singularities are drawn blue (0x1f5fff): some strongly blue pixels must be there.
  EXPECT_GT(s["blue"].get<int>(), 20) << s.dump();
}

// The page counts what it draws with its own code; on a real run they must agree with the figures
// the stage tools wrote into their sidecars (independent implementations: lq-field's index
// computation, lq-param's flip test, lq-stats-style valences in lq-extract).
TEST(LqView, PageFiguresAgreeWithThePipelineSidecarsOnARealMesh) {
  ASSERT_TRUE(chromium_present()) << "chromium not found: run scripts/install-viewer-deps";
  const std::string dir = lq::test::temp_dir("view-pipeline"), stem = dir + "/bumpy";
  const std::string mesh = lq::test::test_data("bumpy_small_2k.off");
  for (const std::string& cmd :
       {lq::test::tool_path("lq-normals") + " -q " + mesh + " -o " + stem + ".normals.ply --relative-edge-length 0.05",
        lq::test::tool_path("lq-field") + " -q " + stem + ".normals.ply -o " + stem + ".field.ply",
        lq::test::tool_path("lq-param") + " -q " + stem + ".field.ply -o " + stem + ".param.ply",
        lq::test::tool_path("lq-extract") + " -q " + stem + ".param.ply -o " + stem + ".quads.obj"}) {
    const auto r = run_command(cmd);
    ASSERT_EQ(r.exit_code, 0) << cmd << "\n" << r.err;
  }
  const auto r = run_command(tool() + " -q --input " + mesh + " --normals " + stem + ".normals.ply --field " + stem +
                             ".field.ply --param " + stem + ".param.ply --quads " + stem + ".quads.obj -o " + stem +
                             ".view.html");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto shot = run_command(scripts() + "/render-png " + stem + ".view.html " + stem +
                                ".png --size 600x450 --state " + dir + "/state.json");
  ASSERT_EQ(shot.exit_code, 0) << shot.err;
  const nlohmann::json state = lq::test::read_json(dir + "/state.json");
  ASSERT_TRUE(state["ready"].get<bool>()) << state.dump();
  const auto& L = state["layers"];
  EXPECT_EQ(L["input"]["count"], 2496);

  const nlohmann::json field = lq::test::read_json(stem + ".field.json")["stats"];
  EXPECT_EQ(L["field"]["singularities"], field["singularity_count"]) << L["field"].dump();
  EXPECT_DOUBLE_EQ(L["field"]["index_sum"].get<double>() / 4, field["index_sum"].get<double>());
  std::map<std::string, int> by_quarter;
  for (const auto& sing : field["singularities"]) ++by_quarter[std::to_string(int(std::lround(4 * sing["index"].get<double>())))];
  for (const auto& [q, n] : by_quarter) EXPECT_EQ(L["field"]["by_index"][q], n) << "index " << q << "/4";

  const nlohmann::json param = lq::test::read_json(stem + ".param.json")["stats"];
  EXPECT_EQ(L["param"]["flipped"], param["flipped"]);
  EXPECT_EQ(L["param"]["seams"], param["seam_edges"]);

  const nlohmann::json quads = lq::test::read_json(stem + ".quads.json")["stats"];
  EXPECT_EQ(L["quads"]["count"], quads["faces"]);
  EXPECT_EQ(L["quads"]["quads"], quads["quads"]);
  EXPECT_EQ(L["quads"]["irregular"], quads["irregular_vertices"]);
  EXPECT_EQ(L["quads"]["boundary_edges"], quads["boundary_edges"]);
  for (const auto& [valence, n] : quads["valence_histogram"].items())
    EXPECT_EQ(L["quads"]["valence"][valence], n) << "valence " << valence << ": " << L["quads"].dump();
  // The default view is the most downstream stage: the quad mesh.
  EXPECT_EQ(state["visible"], nlohmann::json({"quads"}));
}

}  // namespace
