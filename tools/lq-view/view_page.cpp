// lq-view's page builder: stage files -> typed arrays -> base64 in one JSON object -> the HTML
// template with three.js inlined. All drawing (glyphs, checkerboard, valences) happens in the
// page, so what the page reports is what it built.
#include "view_page.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "lq/formats/read_mesh.h"
#include "lq/formats/field_stage.h"
#include "lq/formats/normals_stage.h"
#include "lq/formats/param_stage.h"
#include "lq/formats/stage_io.h"
#include "lq/util/errors.h"

namespace lq::view {
namespace {

namespace fs = std::filesystem;
using formats::Element;
using nlohmann::json;

// The page template and the viewer script, kept as (almost) plain HTML/JS files beside this one.
const char* const kPageTemplate =
#include "viewer.html.inc"
    ;
const char* const kViewerScript =
#include "viewer.js.inc"
    ;

std::string base64(const void* data, size_t size) {
  static const char* const table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < size; i += 3) {
    const unsigned v = (p[i] << 16) | (p[i + 1] << 8) | p[i + 2];
    out += table[v >> 18];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += table[v & 63];
  }
  if (i < size) {
    const unsigned v = (p[i] << 16) | (i + 1 < size ? p[i + 1] << 8 : 0);
    out += table[v >> 18];
    out += table[(v >> 12) & 63];
    out += i + 1 < size ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// Typed arrays are little-endian in every browser we target, and the values are copied as the
// host stores them: the page is right on little-endian hosts only.
template <class T>
std::string encode(const std::vector<T>& values) {
  static_assert(std::numeric_limits<float>::is_iec559, "Float32Array needs IEEE floats");
  const std::uint16_t probe = 1;
  if (*reinterpret_cast<const unsigned char*>(&probe) != 1) throw InputError("lq-view needs a little-endian machine");
  return base64(values.data(), values.size() * sizeof(T));
}

// Row-major float32 copy of a #rows by cols matrix.
std::string encode_f32(const Eigen::MatrixXd& M) {
  std::vector<float> v(size_t(M.rows() * M.cols()));
  for (Eigen::Index r = 0; r < M.rows(); ++r)
    for (Eigen::Index c = 0; c < M.cols(); ++c) v[size_t(r * M.cols() + c)] = float(M(r, c));
  return encode(v);
}

std::string encode_u32(const Eigen::MatrixXi& M) {
  std::vector<std::uint32_t> v(size_t(M.rows() * M.cols()));
  for (Eigen::Index r = 0; r < M.rows(); ++r)
    for (Eigen::Index c = 0; c < M.cols(); ++c) v[size_t(r * M.cols() + c)] = std::uint32_t(M(r, c));
  return encode(v);
}

template <class T>
std::string encode_column(const Eigen::VectorXd& x) {
  std::vector<T> v(size_t(x.size()));
  for (Eigen::Index i = 0; i < x.size(); ++i) v[size_t(i)] = T(x(i));
  return encode(v);
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}

// Inline text cannot contain "</script" (it would end the element); in JavaScript that text only
// occurs inside strings, regular expressions and comments, where "<\/" means the same.
std::string script_safe(std::string text) {
  replace_all(text, "</script", "<\\/script");
  replace_all(text, "</SCRIPT", "<\\/SCRIPT");
  return text;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '@': out += "&#64;"; break;  // a title holding "@@DATA@@" must not look like a marker
      default: out += c;
    }
  }
  return out;
}

// Markers are replaced in template order, each searched after the previous insertion, so text
// inserted earlier (paths, three.js) can never be mistaken for a later marker.
void substitute(std::string& page, size_t& from, const std::string& marker, const std::string& text) {
  const size_t at = page.find(marker, from);
  if (at == std::string::npos) throw std::logic_error("lq-view: page template lacks " + marker);
  page.replace(at, marker.size(), text);
  from = at + text.size();
}

std::string read_text(const fs::path& p) { return formats::read_file(p.string()); }

// The shared triangle mesh of the page: from --input or the first stage file.
struct BaseMesh {
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
  std::string from;
  bool present() const { return F.rows() > 0; }
};

// Every stage file of one run carries the same mesh; mixing runs would draw nonsense.
void check_same_mesh(BaseMesh& base, const formats::StageFile& file, const std::string& path) {
  const Eigen::MatrixX3i F = file.faces();
  if (!base.present()) {
    base.V = file.vertices();
    base.F = F;
    base.from = path;
    return;
  }
  if (size_t(base.V.rows()) != file.count(Element::Vertex) || base.F.rows() != F.rows() || base.F != F)
    throw InputError("its mesh (" + std::to_string(file.count(Element::Vertex)) + " vertices, " +
                     std::to_string(F.rows()) + " faces) is not the mesh of " + base.from + " (" +
                     std::to_string(base.V.rows()) + " vertices, " + std::to_string(base.F.rows()) +
                     " faces): give the files of one run");
}

json layer_header(const std::string& path, const nlohmann::json& sidecar) {
  json j = {{"path", path}};
  if (sidecar.is_object() && sidecar.contains("stats")) j["stats"] = sidecar["stats"];
  return j;
}

// The seams of a parametrization as #seams by 2 vertex pairs.
Eigen::MatrixXi seam_edges(const TriMesh& mesh, const Parametrization& param) {
  const Eigen::MatrixX2i E = formats::edge_vertex_pairs(mesh);
  Eigen::MatrixXi out(std::count(param.seam.begin(), param.seam.end(), 1), 2);
  for (Eigen::Index e = 0, k = 0; e < E.rows(); ++e)
    if (param.seam[size_t(e)]) out.row(k++) = E.row(e);
  return out;
}

// A per-element flag or count as a column for encode_column.
template <class T>
Eigen::VectorXd as_column(const std::vector<T>& v) {
  Eigen::VectorXd out(Eigen::Index(v.size()));
  for (size_t k = 0; k < v.size(); ++k) out[Eigen::Index(k)] = double(v[k]);
  return out;
}

}  // namespace

std::string find_three_dir(const std::string& explicit_dir) {
  std::vector<fs::path> tried;
  auto ok = [&](const fs::path& d) {
    tried.push_back(d);
    std::error_code ec;
    return fs::exists(d / "build" / "three.module.js", ec);
  };
  if (!explicit_dir.empty()) {
    if (ok(explicit_dir)) return explicit_dir;
    throw InputError("--three-dir " + explicit_dir + ": no build/three.module.js there");
  }
  if (const char* env = std::getenv("LQ_THREE_DIR"); env && *env && ok(env)) return env;
#ifdef LQ_THREE_DIR
  if (ok(LQ_THREE_DIR)) return LQ_THREE_DIR;
#endif
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    fs::path d = exe.parent_path();
    for (int up = 0; up < 5 && !d.empty(); ++up, d = d.parent_path()) {
      if (ok(d / "scripts" / "viewer" / "node_modules" / "three")) return (d / "scripts/viewer/node_modules/three").string();
      if (d == d.root_path()) break;
    }
  }
  std::string where;
  for (const auto& t : tried) where += (where.empty() ? "" : ", ") + t.string();
  throw InputError("three.js not found (looked in " + (where.empty() ? std::string("nowhere") : where) +
                   "): run scripts/install-viewer-deps, or pass --three-dir DIR (the npm package folder)");
}

ViewAssets load_assets(const std::string& three_dir) {
  const fs::path d(three_dir);
  ViewAssets a;
  a.dir = three_dir;
  a.three_core = read_text(d / "build" / "three.core.js");
  a.three_module = read_text(d / "build" / "three.module.js");
  a.orbit_controls = read_text(d / "examples" / "jsm" / "controls" / "OrbitControls.js");
  // The page loader turns these imports into blob: URLs; if a future three.js changes them, fail
  // here with a clear message instead of shipping a page that stays blank.
  if (a.three_module.find("from './three.core.js'") == std::string::npos)
    throw InputError(three_dir + ": build/three.module.js does not import './three.core.js' (three.js version "
                     "not supported; scripts/viewer/package.json pins the one that is)");
  if (a.orbit_controls.find("from 'three'") == std::string::npos)
    throw InputError(three_dir + ": OrbitControls.js does not import 'three' (three.js version not supported)");
  return a;
}

namespace {

// The layers read so far: the mesh they share, their JSON and the normals layer's normals.
struct Layers {
  BaseMesh base;
  json layers = json::object();
  Eigen::MatrixXd normals;  // of the normals layer, if given
};

void add_input_layer(Layers& L, const std::string& path, const WarningSink& warn) {
  const formats::InputMesh mesh = formats::read_mesh(path, {}, warn);
  const formats::StageFile file("", mesh.mesh);
  check_same_mesh(L.base, file, path);
  L.layers["input"] = {{"path", path}};
}

void add_normals_layer(Layers& L, const std::string& path, const WarningSink& warn) {
  const formats::NormalsStage s = formats::read_normals_stage(path, warn);
  check_same_mesh(L.base, s.source.file, path);
  json j = layer_header(path, s.source.sidecar);
  L.normals = s.normals;
  j["normals"] = encode_f32(L.normals);
  L.layers["normals"] = j;
}

void add_field_layer(Layers& L, const std::string& path, const WarningSink& warn) {
  const formats::FieldStage s = formats::read_field_stage(path, warn);
  check_same_mesh(L.base, s.source.file, path);
  json j = layer_header(path, s.source.sidecar);
  j["cross"] = encode_f32(s.field.reference);
  // The second arm is n̂ × w₀ in the filtered tangent plane. Forwarded normals equal to the
  // normals layer's are not sent twice.
  if (L.normals.size() == 0 || L.normals != s.field.normals) j["normals"] = encode_f32(s.field.normals);
  Eigen::VectorXd index = Eigen::VectorXd::Zero(Eigen::Index(s.mesh.n_vertices()));
  for (const Singularity& v : s.field.singularities) index[v.vertex] = v.quarters;
  j["index"] = encode_column<std::int8_t>(index);
  L.layers["field"] = j;
}

void add_param_layer(Layers& L, const std::string& path, const WarningSink& warn) {
  const formats::ParamStage s = formats::read_param_stage(path, warn);
  check_same_mesh(L.base, s.source.file, path);
  json j = layer_header(path, s.source.sidecar);
  j["uv"] = encode_f32(s.param.corner_uv);
  j["flipped"] = encode_column<std::uint8_t>(as_column(s.param.flipped));
  const Eigen::MatrixXi seams = seam_edges(s.mesh, s.param);
  if (seams.rows()) j["seams"] = encode_u32(seams);
  L.layers["param"] = j;
}

// The quad mesh (any polygon mesh) and the stats of its sidecar, when there is one.
void add_quads_layer(Layers& L, const std::string& path, const WarningSink& warn) {
  const formats::PolygonSoup soup = formats::read_polygon_soup(path);
  if (soup.points.empty() || soup.n_faces() == 0) throw InputError("quad mesh has no faces");
  std::vector<float> P;
  P.reserve(soup.points.size() * 3);
  for (const auto& p : soup.points) P.insert(P.end(), {float(p.x()), float(p.y()), float(p.z())});
  std::vector<std::uint32_t> offsets(soup.face_offsets.begin(), soup.face_offsets.end()), idx;
  idx.reserve(soup.face_indices.size());
  for (size_t k = 0; k < soup.face_indices.size(); ++k) {
    const std::int64_t i = soup.face_indices[k];
    if (i < 0 || size_t(i) >= soup.points.size())
      throw InputError("face index " + std::to_string(i + soup.index_base) + " out of range (" +
                       std::to_string(soup.points.size()) + " vertices)");
    idx.push_back(std::uint32_t(i));
  }
  json j = {{"path", path}, {"positions", encode(P)}, {"offsets", encode(offsets)}, {"indices", encode(idx)}};
  const fs::path side = fs::path(path).replace_extension(".json");
  std::error_code ec;
  if (fs::exists(side, ec)) {
    try {
      const json sc = json::parse(formats::read_file(side.string()));
      if (sc.contains("stats")) j["stats"] = sc["stats"];
    } catch (const json::exception&) {
      if (warn) warn(side.string() + ": not JSON, figures not shown");
    }
  }
  L.layers["quads"] = j;
}

// Every layer given, in pipeline order; current_file names the one being read.
Layers read_layers(const ViewInputs& in, const WarningSink& warn, std::string& current_file) {
  Layers L;
  using Reader = void (*)(Layers&, const std::string&, const WarningSink&);
  const std::pair<const std::string*, Reader> readers[] = {
      {&in.input, add_input_layer}, {&in.normals, add_normals_layer}, {&in.field, add_field_layer},
      {&in.param, add_param_layer}, {&in.quads, add_quads_layer}};
  for (const auto& [path, read] : readers) {
    if (path->empty()) continue;
    current_file = *path;
    read(L, *path, warn);
  }
  current_file.clear();
  // The stage files name the mesh they were made from (json objects keep their keys sorted, so
  // the order of insertion does not matter).
  if (L.base.present() && !L.layers.contains("input")) L.layers["input"] = {{"path", L.base.from}};
  return L;
}

std::string page_title(const ViewInputs& in) {
  if (!in.title.empty()) return in.title;
  for (const std::string* p : {&in.input, &in.normals, &in.field, &in.param, &in.quads})
    if (!p->empty()) return fs::path(*p).filename().string();
  return "";
}

// The page template with the title, the data and the scripts filled in.
std::string fill_template(const std::string& title, const json& data, const ViewAssets& assets) {
  std::string data_text = data.dump(-1, ' ', false, json::error_handler_t::replace);
  // In JSON '<' occurs only inside strings, where "\u003c" means the same; with none left no
  // name or sidecar string can end the script element ("</script") or open an HTML comment
  // ("<!--") that would swallow the rest of the page.
  replace_all(data_text, "<", "\\u003c");

  std::string page = kPageTemplate;
  size_t at = 0;
  replace_all(page, "@@TITLE@@", html_escape(title));  // the <title> and the heading
  substitute(page, at, "@@DATA@@", data_text);
  substitute(page, at, "@@THREE_CORE@@", script_safe(assets.three_core));
  substitute(page, at, "@@THREE_MODULE@@", script_safe(assets.three_module));
  substitute(page, at, "@@ORBIT_CONTROLS@@", script_safe(assets.orbit_controls));
  substitute(page, at, "@@VIEWER@@", script_safe(kViewerScript));
  return page;
}

}  // namespace

std::string view_page(const ViewInputs& in, const ViewAssets& assets, const WarningSink& warn,
                      std::string& current_file) {
  if (in.input.empty() && in.normals.empty() && in.field.empty() && in.param.empty() && in.quads.empty())
    throw InputError("nothing to show: give --input, --normals, --field, --param or --quads");
  if (in.max_glyphs < 1) throw InputError("--max-glyphs must be at least 1");

  const Layers L = read_layers(in, warn, current_file);
  const std::string title = page_title(in);
  json data = {{"title", title}, {"max_glyphs", in.max_glyphs}, {"layers", L.layers}};
  if (L.base.present()) {
    data["mesh"] = {{"vertices", L.base.V.rows()},
                    {"faces", L.base.F.rows()},
                    {"positions", encode_f32(L.base.V)},
                    {"triangles", encode_u32(L.base.F)}};
  }
  return fill_template(title, data, assets);
}

}  // namespace lq::view
