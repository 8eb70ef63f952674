// PLY parser (ascii, binary_little_endian, binary_big_endian): the header is parsed first, then
// the data of every element in order, bounds-checked, so a short file is reported as truncated
// with the byte counts. Only vertex x/y/z and face vertex_indices (or vertex_index) are kept;
// all other elements and properties are skipped by their declared types.
#include <charconv>
#include <cmath>
#include <cstring>
#include <string>

#include "lq/util/errors.h"
#include "read_mesh_internal.h"

namespace lq::formats::detail {

namespace {

enum class Type { I8, U8, I16, U16, I32, U32, F32, F64, None };

Type type_from_name(std::string_view n) {
  if (n == "char" || n == "int8") return Type::I8;
  if (n == "uchar" || n == "uint8") return Type::U8;
  if (n == "short" || n == "int16") return Type::I16;
  if (n == "ushort" || n == "uint16") return Type::U16;
  if (n == "int" || n == "int32") return Type::I32;
  if (n == "uint" || n == "uint32") return Type::U32;
  if (n == "float" || n == "float32") return Type::F32;
  if (n == "double" || n == "float64") return Type::F64;
  return Type::None;
}

int type_size(Type t) {
  switch (t) {
    case Type::I8:
    case Type::U8:
      return 1;
    case Type::I16:
    case Type::U16:
      return 2;
    case Type::I32:
    case Type::U32:
    case Type::F32:
      return 4;
    case Type::F64:
      return 8;
    case Type::None:
      return 0;
  }
  return 0;
}

bool is_integer(Type t) { return t != Type::F32 && t != Type::F64; }

struct Property {
  std::string name;
  Type type = Type::None;   // value type
  Type count = Type::None;  // list count type; None for a scalar
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> props;
  std::size_t header_line = 0;
};

enum class Encoding { Ascii, Little, Big };

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t b = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > b) out.push_back(line.substr(b, i - b));
  }
  return out;
}

// Reads values one by one from the data section, in either encoding.
class Reader {
 public:
  Reader(std::string_view data, std::size_t pos, Encoding enc) : d_(data), pos_(pos), enc_(enc) {}

  // Reads one value of type t as double (integers up to 2^32 are exact).
  // Returns false at the end of the data (binary: not enough bytes; ascii: no more tokens).
  bool value(Type t, double& v) {
    if (enc_ == Encoding::Ascii) return ascii_value(t, v);
    const int n = type_size(t);
    if (pos_ + n > d_.size()) return false;
    unsigned char b[8];
    std::memcpy(b, d_.data() + pos_, n);
    pos_ += n;
    if (enc_ == Encoding::Big)
      for (int i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (t) {
      case Type::I8:
        v = static_cast<signed char>(b[0]);
        break;
      case Type::U8:
        v = b[0];
        break;
      case Type::I16: {
        std::int16_t x;
        std::memcpy(&x, b, 2);
        v = x;
        break;
      }
      case Type::U16: {
        std::uint16_t x;
        std::memcpy(&x, b, 2);
        v = x;
        break;
      }
      case Type::I32: {
        std::int32_t x;
        std::memcpy(&x, b, 4);
        v = x;
        break;
      }
      case Type::U32: {
        std::uint32_t x;
        std::memcpy(&x, b, 4);
        v = x;
        break;
      }
      case Type::F32: {
        float x;
        std::memcpy(&x, b, 4);
        v = x;
        break;
      }
      case Type::F64: {
        std::memcpy(&v, b, 8);
        break;
      }
      case Type::None:
        return false;
    }
    return true;
  }
  std::size_t pos() const { return pos_; }
  // ascii: move to the next token so that line() is the line it starts on.
  void skip_space() {
    if (enc_ != Encoding::Ascii) return;
    while (pos_ < d_.size() &&
           (d_[pos_] == ' ' || d_[pos_] == '\t' || d_[pos_] == '\r' || d_[pos_] == '\n')) {
      if (d_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  std::uint32_t line() const { return line_; }
  // ascii: the token that failed to parse, if any.
  std::string_view bad_token() const { return bad_; }

 private:
  bool ascii_value(Type t, double& v) {
    skip_space();
    if (pos_ >= d_.size()) return false;
    std::size_t e = pos_;
    while (e < d_.size() && d_[e] != ' ' && d_[e] != '\t' && d_[e] != '\r' && d_[e] != '\n') ++e;
    const char* b = d_.data() + pos_;
    if (*b == '+') ++b;
    std::from_chars_result r{};
    if (is_integer(t)) {
      std::int64_t x = 0;
      r = std::from_chars(b, d_.data() + e, x);
      v = static_cast<double>(x);
    } else {
      r = std::from_chars(b, d_.data() + e, v);
    }
    if (r.ec != std::errc() || r.ptr != d_.data() + e) {
      bad_ = d_.substr(pos_, e - pos_);
      throw_bad_ = true;
      return false;
    }
    pos_ = e;
    return true;
  }

 public:
  bool failed_on_token() const { return throw_bad_; }

 private:
  std::string_view d_;
  std::size_t pos_;
  Encoding enc_;
  std::uint32_t line_ = 0;
  std::string_view bad_;
  bool throw_bad_ = false;
};

// Minimum bytes an element instance needs in binary: scalars, list counts, and 3 entries for
// vertex index lists (a face has at least 3), 0 for other lists.
std::uint64_t min_size(const Element& e) {
  std::uint64_t s = 0;
  for (const auto& p : e.props)
    s += p.count == Type::None ? type_size(p.type)
                               : type_size(p.count) + (e.name == "face" ? 3 * type_size(p.type) : 0);
  return s;
}

// The header: encoding, elements with their properties, where the data starts.
struct PlyHeader {
  Encoding encoding = Encoding::Ascii;
  std::vector<Element> elements;
  std::string format;       // "PLY <encoding>"
  std::size_t bytes = 0;    // of the header, end_header's line included
  std::uint32_t lines = 0;  // of the header
};

PlyHeader parse_header(std::string_view data) {
  PlyHeader h;
  std::size_t pos = 0;
  std::uint32_t& line_no = h.lines;
  auto next_line = [&](std::string_view& line) {
    if (pos >= data.size()) return false;
    std::size_t e = data.find('\n', pos);
    if (e == std::string_view::npos) e = data.size();
    line = data.substr(pos, e - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = e + 1;
    ++line_no;
    return true;
  };
  auto header_error = [&](const std::string& what, std::string_view line) {
    return InputError("PLY header line " + std::to_string(line_no) + ": " + what + ": " + quote(line));
  };
  std::string_view line;
  if (!next_line(line) || line != "ply") throw InputError("not a PLY file: it does not start with 'ply'");
  Encoding& enc = h.encoding;
  std::vector<Element>& elements = h.elements;
  bool have_format = false, ended = false;
  while (next_line(line)) {
    const auto tok = split(line);
    if (tok.empty()) continue;
    if (tok[0] == "comment" || tok[0] == "obj_info") continue;
    if (tok[0] == "format") {
      if (tok.size() != 3 || (tok[2] != "1.0" && tok[2] != "1"))
        throw header_error("expected 'format <encoding> 1.0'", line);
      if (tok[1] == "ascii")
        enc = Encoding::Ascii;
      else if (tok[1] == "binary_little_endian")
        enc = Encoding::Little;
      else if (tok[1] == "binary_big_endian")
        enc = Encoding::Big;
      else
        throw header_error("unknown encoding", line);
      have_format = true;
      h.format = "PLY " + std::string(tok[1]);
    } else if (tok[0] == "element") {
      Element e;
      e.name = tok.size() == 3 ? std::string(tok[1]) : "";
      auto r = tok.size() == 3 ? std::from_chars(tok[2].data(), tok[2].data() + tok[2].size(), e.count)
                               : std::from_chars_result{nullptr, std::errc::invalid_argument};
      if (r.ec != std::errc() || r.ptr != tok[2].data() + tok[2].size())
        throw header_error("expected 'element <name> <count>'", line);
      e.header_line = line_no;
      elements.push_back(std::move(e));
    } else if (tok[0] == "property") {
      if (elements.empty()) throw header_error("property before any element", line);
      Property p;
      if (tok.size() == 5 && tok[1] == "list") {
        p.count = type_from_name(tok[2]);
        p.type = type_from_name(tok[3]);
        p.name = tok[4];
        if (p.count == Type::None || p.type == Type::None || !is_integer(p.count))
          throw header_error("unknown list types", line);
      } else if (tok.size() == 3) {
        p.type = type_from_name(tok[1]);
        p.name = tok[2];
        if (p.type == Type::None) throw header_error("unknown property type", line);
      } else {
        throw header_error("expected 'property <type> <name>' or 'property list <type> <type> <name>'", line);
      }
      elements.back().props.push_back(p);
    } else if (tok[0] == "end_header") {
      ended = true;
      break;
    } else {
      throw header_error("not a PLY header keyword", line);
    }
  }
  if (!have_format) throw InputError("PLY header has no 'format' line");
  if (!ended) throw InputError("truncated: the PLY header has no 'end_header'");
  h.bytes = pos;
  return h;

}

// The elements and properties the soup is made of.
struct PlyColumns {
  const Element* vertex = nullptr;
  const Element* face = nullptr;
  int xyz[3] = {-1, -1, -1};  // vertex property of each coordinate
  int indices = -1;           // face property vertex_indices
  bool single_precision = false;
};

PlyColumns find_columns(const std::vector<Element>& elements) {
  PlyColumns c;
  const Element*& vertex = c.vertex;
  const Element*& face = c.face;
  for (const auto& e : elements) {
    if (e.name == "vertex") vertex = &e;
    if (e.name == "face") face = &e;
    if (e.name == "tristrips" && e.count > 0)
      throw InputError("PLY 'tristrips' element is not supported: unroll the strips into faces");
  }
  int* ix = c.xyz;
  int& iface = c.indices;
  if (vertex) {
    for (std::size_t k = 0; k < vertex->props.size(); ++k) {
      const auto& p = vertex->props[k];
      for (int k3 = 0; k3 < 3; ++k3)
        if (p.name == std::string(1, static_cast<char>('x' + k3)) && p.count == Type::None)
          ix[k3] = static_cast<int>(k);
    }
    // Required whatever the count: an element without x y z is not a vertex list, and every
    // later use indexes the properties by them.
    for (int k3 = 0; k3 < 3; ++k3)
      if (ix[k3] < 0)
        throw InputError(std::string("PLY vertex element has no scalar property '") +
                         static_cast<char>('x' + k3) + "'");
    c.single_precision = true;
    for (int k3 = 0; k3 < 3; ++k3)
      if (vertex->props[ix[k3]].type != Type::F32) c.single_precision = false;
  }
  if (face) {
    for (std::size_t k = 0; k < face->props.size(); ++k) {
      const auto& p = face->props[k];
      if ((p.name == "vertex_indices" || p.name == "vertex_index") && p.count != Type::None)
        iface = static_cast<int>(k);
    }
    if (iface < 0 && face->count > 0)
      throw InputError("PLY face element has no list property 'vertex_indices'");
    if (iface >= 0 && !is_integer(face->props[iface].type))
      throw InputError("PLY face property 'vertex_indices' has a non-integer type");
  }
  return c;
}

// The data, element by element, in header order.
void read_data(std::string_view data, const PlyHeader& h, const PlyColumns& col, PolygonSoup& soup) {
  std::uint64_t min_total = 0;  // bytes the header implies at least (binary), for messages
  for (const auto& e : h.elements) min_total += e.count * min_size(e);
  const std::size_t available = data.size() - std::min(data.size(), h.bytes);
  if (h.encoding != Encoding::Ascii && min_total > available)
    throw InputError("truncated: expected at least " + std::to_string(min_total) +
                     " bytes of vertex/face data (" +
                     (col.vertex ? std::to_string(col.vertex->count) : std::string("0")) + " vertices, " +
                     (col.face ? std::to_string(col.face->count) : std::string("0")) + " faces), the file has " +
                     std::to_string(available));
  Reader in(data, h.bytes, h.encoding);
  auto fail = [&](const Element& e, std::uint64_t i) {
    if (h.encoding == Encoding::Ascii) {
      const std::string where = "PLY data line " + std::to_string(h.lines + in.line() + 1) + ", " + e.name +
                                " " + std::to_string(i);
      if (in.failed_on_token()) return InputError(where + ": not a number: " + quote(in.bad_token()));
      return InputError("truncated: " + where + " (of " + std::to_string(e.count) + ") is missing");
    }
    return InputError("truncated: the data ends inside " + e.name + " " + std::to_string(i) + " of " +
                      std::to_string(e.count) + " (file has " + std::to_string(data.size()) + " bytes)");
  };
  std::vector<std::int64_t> idx;
  for (const auto& e : h.elements) {
    if (e.props.empty()) continue;  // no data, whatever the count says
    const bool is_vertex = &e == col.vertex, is_face = &e == col.face;
    if (is_vertex) {
      soup.points.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(e.count, data.size() / 6)));
      if (h.encoding == Encoding::Ascii) soup.point_lines.reserve(soup.points.capacity());
    }
    if (is_face) {
      const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(e.count, data.size() / 4));
      soup.face_offsets.reserve(n + 1);
      soup.face_indices.reserve(3 * n);
    }
    for (std::uint64_t i = 0; i < e.count; ++i) {
      Eigen::Vector3d x(0, 0, 0);
      in.skip_space();
      const std::uint32_t first_line = h.lines + in.line() + 1;
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        const auto& p = e.props[k];
        double v = 0;
        if (p.count == Type::None) {
          if (!in.value(p.type, v)) throw fail(e, i);
          if (is_vertex)
            for (int c = 0; c < 3; ++c)
              if (col.xyz[c] == static_cast<int>(k)) x[c] = v;
          continue;
        }
        if (!in.value(p.count, v)) throw fail(e, i);
        if (v < 0 || v > 1e6)
          throw InputError(e.name + " " + std::to_string(i) + ": list length " + std::to_string(v) +
                           " is not plausible");
        const auto n = static_cast<std::size_t>(v);
        const bool keep = is_face && static_cast<int>(k) == col.indices;
        if (keep) idx.resize(n);
        for (std::size_t j = 0; j < n; ++j) {
          if (!in.value(p.type, v)) throw fail(e, i);
          if (keep) idx[j] = std::abs(v) < 9e18 ? static_cast<std::int64_t>(v) : -1;  // -1: out of range
        }
        if (keep) soup.add_face(idx.data(), n, h.encoding == Encoding::Ascii ? h.lines + in.line() + 1 : 0);
      }
      if (is_vertex) {
        soup.points.push_back(x);
        if (h.encoding == Encoding::Ascii) soup.point_lines.push_back(first_line);
      }
    }
  }
  if (h.encoding != Encoding::Ascii && in.pos() < data.size())
    soup.notes.push_back(std::to_string(data.size() - in.pos()) + " bytes after the PLY data ignored");
}

}  // namespace

PolygonSoup parse_ply(std::string_view data) {
  PolygonSoup soup;
  const PlyHeader h = parse_header(data);
  soup.format = h.format;
  const PlyColumns col = find_columns(h.elements);
  soup.single_precision = col.single_precision;
  read_data(data, h, col, soup);
  if (h.encoding == Encoding::Ascii && soup.face_lines.size() != soup.n_faces()) soup.face_lines.clear();
  return soup;
}

}  // namespace lq::formats::detail
