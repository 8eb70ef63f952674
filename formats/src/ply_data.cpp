#include "lq/formats/ply_data.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <limits>
#include <sstream>

#include "lq/formats/comment_text.h"
#include "lq/util/errors.h"

namespace lq::formats {
namespace {

size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8: return 1;
    case PlyType::Int16:
    case PlyType::UInt16: return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 0;
}

bool parse_type(const std::string& s, PlyType& t) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::Int8},     {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},     {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
      {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
      {"float64", PlyType::Float64}};
  for (const auto& [name, type] : names)
    if (s == name) {
      t = type;
      return true;
    }
  return false;
}

template <typename T>
T load(const char* p, bool swap) {
  char buf[sizeof(T)];
  std::memcpy(buf, p, sizeof(T));
  if (swap)
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(buf[i], buf[sizeof(T) - 1 - i]);
  T v;
  std::memcpy(&v, buf, sizeof(T));
  return v;
}

double decode(const char* p, PlyType t, bool swap) {
  switch (t) {
    case PlyType::Int8: return load<int8_t>(p, swap);
    case PlyType::UInt8: return load<uint8_t>(p, swap);
    case PlyType::Int16: return load<int16_t>(p, swap);
    case PlyType::UInt16: return load<uint16_t>(p, swap);
    case PlyType::Int32: return load<int32_t>(p, swap);
    case PlyType::UInt32: return load<uint32_t>(p, swap);
    case PlyType::Float32: return load<float>(p, swap);
    case PlyType::Float64: return load<double>(p, swap);
  }
  return 0;
}

// Writes at the cursor of a buffer sized beforehand (a fixed-size memcpy the compiler inlines;
// appending to a std::string value by value cost a library call per value).
template <typename T>
void store(char*& cursor, double v) {
  const T x = static_cast<T>(v);
  std::memcpy(cursor, &x, sizeof(T));
  cursor += sizeof(T);
}

void encode(char*& cursor, double v, PlyType t) {
  switch (t) {
    case PlyType::Int8: store<int8_t>(cursor, v); break;
    case PlyType::UInt8: store<uint8_t>(cursor, v); break;
    case PlyType::Int16: store<int16_t>(cursor, v); break;
    case PlyType::UInt16: store<uint16_t>(cursor, v); break;
    case PlyType::Int32: store<int32_t>(cursor, v); break;
    case PlyType::UInt32: store<uint32_t>(cursor, v); break;
    case PlyType::Float32: store<float>(cursor, v); break;
    case PlyType::Float64: store<double>(cursor, v); break;
  }
}

bool is_integer(PlyType t) { return t != PlyType::Float32 && t != PlyType::Float64; }

// The fewest bytes one element can take: binary, its scalars and list counts (a list may be
// empty); ASCII, one digit and one separator per value.
size_t min_bytes(const PlyElement& e, bool ascii) {
  size_t n = 0;
  for (const auto& p : e.properties) n += ascii ? 2 : p.is_list ? type_size(p.count_type) : type_size(p.type);
  return n;
}

InputError error(const std::string& what, const std::string& msg) { return InputError(msg); }

enum class Format { Ascii, BinaryLE, BinaryBE };

// The header: elements and properties (no values yet), the format, and where the data starts.
struct PlyHeader {
  PlyData data;
  Format format = Format::Ascii;
  size_t body = 0;
};

PlyHeader parse_header(const std::string& bytes, const std::string& what) {
  PlyHeader h;
  if (bytes.compare(0, 4, "ply\n") != 0 && bytes.compare(0, 5, "ply\r\n") != 0)
    throw error(what, "not a PLY file (no 'ply' magic line)");
  const size_t end = bytes.find("end_header");
  if (end == std::string::npos) throw error(what, "PLY header has no 'end_header'");
  h.body = bytes.find('\n', end);
  if (h.body == std::string::npos) throw error(what, "PLY header is not terminated by a newline");
  ++h.body;

  PlyData& data = h.data;
  Format& format = h.format;
  bool have_format = false;
  std::istringstream header(bytes.substr(0, end));
  std::string line;
  int line_no = 0;
  while (std::getline(header, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (word.empty() || word == "ply" || word == "obj_info") continue;
    const std::string where = "PLY header line " + std::to_string(line_no) + " ('" + line + "')";
    if (word == "format") {
      std::string f, version;
      ls >> f >> version;
      if (f == "ascii") format = Format::Ascii;
      else if (f == "binary_little_endian") format = Format::BinaryLE;
      else if (f == "binary_big_endian") format = Format::BinaryBE;
      else throw error(what, where + ": unknown format");
      have_format = true;
    } else if (word == "comment") {
      std::string rest;
      std::getline(ls, rest);
      if (!rest.empty() && rest.front() == ' ') rest.erase(0, 1);
      data.comments.push_back(rest);
    } else if (word == "element") {
      PlyElement e;
      std::string count, extra;
      ls >> e.name >> count >> extra;
      const auto parsed = std::from_chars(count.data(), count.data() + count.size(), e.count);
      if (e.name.empty() || count.empty() || !extra.empty() || parsed.ec != std::errc() ||
          parsed.ptr != count.data() + count.size())
        throw error(what, where + ": expected 'element <name> <count>' with a whole non-negative count");
      data.elements.push_back(e);
    } else if (word == "property") {
      if (data.elements.empty()) throw error(what, where + ": property before any element");
      PlyProperty p;
      std::string t;
      ls >> t;
      if (t == "list") {
        std::string ct, vt;
        ls >> ct >> vt >> p.name;
        if (!parse_type(ct, p.count_type) || !parse_type(vt, p.type) || !is_integer(p.count_type))
          throw error(what, where + ": bad list property");
        p.is_list = true;
      } else {
        if (!parse_type(t, p.type)) throw error(what, where + ": unknown property type '" + t + "'");
        ls >> p.name;
      }
      if (p.name.empty()) throw error(what, where + ": property without a name");
      data.elements.back().properties.push_back(p);
    } else {
      throw error(what, where + ": unknown keyword '" + word + "'");
    }
  }
  if (!have_format) throw error(what, "PLY header has no format line");
  return h;
}

// The counts must fit in the bytes there are before anything is allocated: a corrupt count
// is reported as truncation, not as running out of memory. Then the columns are allocated
// (lists get their length from the first element: stage files have fixed-length lists).
void allocate_checked(PlyData& data, Format format, size_t available, const std::string& what) {
  long double needed = 0;
  for (const auto& e : data.elements) needed += (long double)e.count * min_bytes(e, format == Format::Ascii);
  if (needed > (long double)available + 1)  // + 1: the last ASCII value needs no separator
    throw error(what, "truncated: the header's element counts need at least " +
                          std::to_string((unsigned long long)std::min<long double>(needed, 1e19L)) +
                          " bytes of data, the file has " + std::to_string(available));
  for (auto& e : data.elements)
    for (auto& p : e.properties) p.values.resize(Eigen::Index(e.count), p.is_list ? 0 : 1);
}

void read_ascii_body(const std::string& bytes, size_t body, PlyData& data, const std::string& what) {
  const size_t available = bytes.size() - body;
  std::istringstream in(bytes.substr(body));
  for (auto& e : data.elements)
    for (size_t i = 0; i < e.count; ++i)
      for (auto& p : e.properties) {
        auto bad = [&](const std::string& m) {
          return error(what, m + " in element '" + e.name + "' " + std::to_string(i) + ", property '" + p.name + "'");
        };
        if (p.is_list) {
          long long n = -1;
          if (!(in >> n) || n < 0) throw bad(in.eof() ? "truncated ASCII data" : "bad list length");
          if (i == 0) {
            if ((long double)e.count * (long double)(2 * n + 1) > (long double)available)
              throw bad("truncated: a list of length " + std::to_string(n) + " on every element needs more data than the file has");
            p.values.resize(Eigen::Index(e.count), Eigen::Index(n));
          }
          if (n != p.values.cols()) throw bad("list of length " + std::to_string(n) + " where " + std::to_string(p.values.cols()) + " expected");
          for (long long k = 0; k < n; ++k)
            if (!(in >> p.values(Eigen::Index(i), Eigen::Index(k)))) throw bad(in.eof() ? "truncated ASCII data" : "unparsable number");
        } else if (!(in >> p.values(Eigen::Index(i), 0))) {
          throw bad(in.eof() ? "truncated ASCII data" : "unparsable number");
        }
      }
  std::string rest;
  if (in >> rest) throw error(what, "unexpected data after the last element: '" + rest.substr(0, 40) + "'");
}

void read_binary_body(const std::string& bytes, size_t body, bool swap, PlyData& data, const std::string& what) {
  size_t pos = body;
  for (auto& e : data.elements)
    for (size_t i = 0; i < e.count; ++i)
      for (auto& p : e.properties) {
        auto truncated = [&]() {
          return error(what, "truncated: binary data ends in element '" + e.name + "' " + std::to_string(i) +
                                 " of " + std::to_string(e.count) + " (file has " + std::to_string(bytes.size()) + " bytes)");
        };
        if (p.is_list) {
          if (pos + type_size(p.count_type) > bytes.size()) throw truncated();
          const double n = decode(bytes.data() + pos, p.count_type, swap);
          pos += type_size(p.count_type);
          if (i == 0) {
            if (n < 0 || (long double)e.count * (long double)n * type_size(p.type) > (long double)(bytes.size() - pos))
              throw error(what, "truncated: element '" + e.name + "' list '" + p.name + "' of length " +
                                    std::to_string((long long)n) + " on " + std::to_string(e.count) +
                                    " elements needs more data than the file has");
            p.values.resize(Eigen::Index(e.count), Eigen::Index(n));
          }
          if (n != double(p.values.cols()))
            throw error(what, "element '" + e.name + "' " + std::to_string(i) + ": list '" + p.name + "' has length " +
                                  std::to_string(long(n)) + " where " + std::to_string(p.values.cols()) + " expected");
          const size_t need = size_t(n) * type_size(p.type);
          if (pos + need > bytes.size()) throw truncated();
          for (Eigen::Index k = 0; k < p.values.cols(); ++k, pos += type_size(p.type))
            p.values(Eigen::Index(i), k) = decode(bytes.data() + pos, p.type, swap);
        } else {
          if (pos + type_size(p.type) > bytes.size()) throw truncated();
          p.values(Eigen::Index(i), 0) = decode(bytes.data() + pos, p.type, swap);
          pos += type_size(p.type);
        }
      }
  if (pos != bytes.size())
    throw error(what, std::to_string(bytes.size() - pos) + " unexpected bytes after the last element");
}

}  // namespace

const char* ply_type_name(PlyType type) {
  switch (type) {
    case PlyType::Int8: return "char";
    case PlyType::UInt8: return "uchar";
    case PlyType::Int16: return "short";
    case PlyType::UInt16: return "ushort";
    case PlyType::Int32: return "int";
    case PlyType::UInt32: return "uint";
    case PlyType::Float32: return "float";
    case PlyType::Float64: return "double";
  }
  return "?";
}

const PlyProperty* PlyElement::find(const std::string& property) const {
  for (const auto& p : properties)
    if (p.name == property) return &p;
  return nullptr;
}

const PlyElement* PlyData::find(const std::string& element) const {
  for (const auto& e : elements)
    if (e.name == element) return &e;
  return nullptr;
}

PlyElement* PlyData::find(const std::string& element) {
  for (auto& e : elements)
    if (e.name == element) return &e;
  return nullptr;
}

PlyData parse_ply(const std::string& bytes, const std::string& what) {
  PlyHeader h = parse_header(bytes, what);
  allocate_checked(h.data, h.format, bytes.size() - h.body, what);
  if (h.format == Format::Ascii)
    read_ascii_body(bytes, h.body, h.data, what);
  else
    read_binary_body(bytes, h.body, h.format == Format::BinaryBE, h.data, what);
  return std::move(h.data);
}

std::string serialize_ply(const PlyData& data, bool ascii) {
  std::ostringstream h;
  h << "ply\nformat " << (ascii ? "ascii" : "binary_little_endian") << " 1.0\n";
  for (const auto& c : data.comments) h << "comment " << comment_text(c) << "\n";
  for (const auto& e : data.elements) {
    h << "element " << e.name << " " << e.count << "\n";
    for (const auto& p : e.properties) {
      if (p.is_list)
        h << "property list " << ply_type_name(p.count_type) << " " << ply_type_name(p.type) << " " << p.name << "\n";
      else
        h << "property " << ply_type_name(p.type) << " " << p.name << "\n";
    }
  }
  h << "end_header\n";
  std::string out = h.str();
  if (ascii) {
    std::ostringstream b;
    b << std::setprecision(17);
    for (const auto& e : data.elements)
      for (size_t i = 0; i < e.count; ++i) {
        bool first = true;
        for (const auto& p : e.properties) {
          if (p.is_list) {
            b << (first ? "" : " ") << p.values.cols();
            first = false;
          }
          for (Eigen::Index k = 0; k < p.values.cols(); ++k) {
            const double v = p.values(Eigen::Index(i), k);
            b << (first ? "" : " ");
            if (is_integer(p.type)) b << static_cast<long long>(v);
            else if (p.type == PlyType::Float32) b << std::setprecision(9) << static_cast<float>(v) << std::setprecision(17);
            else b << v;
            first = false;
          }
        }
        b << "\n";
      }
    return out + b.str();
  }
  size_t body = 0;
  for (const auto& e : data.elements)
    for (const auto& p : e.properties)
      body += e.count * ((p.is_list ? type_size(p.count_type) : 0) +
                         static_cast<size_t>(p.values.cols()) * type_size(p.type));
  const size_t head = out.size();
  out.resize(head + body);
  char* cursor = &out[0] + head;
  for (const auto& e : data.elements)
    for (size_t i = 0; i < e.count; ++i)
      for (const auto& p : e.properties) {
        if (p.is_list) encode(cursor, double(p.values.cols()), p.count_type);
        for (Eigen::Index k = 0; k < p.values.cols(); ++k) encode(cursor, p.values(Eigen::Index(i), k), p.type);
      }
  return out;
}

}  // namespace lq::formats
