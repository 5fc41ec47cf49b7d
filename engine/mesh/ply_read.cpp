#include "ply_read.hpp"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "blockplan/error.hpp"
#include "fan_mesh.hpp"

namespace blockplan {
namespace {

enum class Kind { signed_int, unsigned_int, floating };

struct Type {
  int size = 0;  ///< bytes; 0: unknown
  Kind kind = Kind::signed_int;
};

Type type_of(const std::string& t) {
  if (t == "char" || t == "int8") return {1, Kind::signed_int};
  if (t == "uchar" || t == "uint8") return {1, Kind::unsigned_int};
  if (t == "short" || t == "int16") return {2, Kind::signed_int};
  if (t == "ushort" || t == "uint16") return {2, Kind::unsigned_int};
  if (t == "int" || t == "int32") return {4, Kind::signed_int};
  if (t == "uint" || t == "uint32") return {4, Kind::unsigned_int};
  if (t == "float" || t == "float32") return {4, Kind::floating};
  if (t == "double" || t == "float64") return {8, Kind::floating};
  return {};
}

struct Property {
  std::string name;
  bool list = false;
  Type count, item;  ///< count: lists only
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

double decode(const unsigned char* p, const Type& t, bool big) {
  unsigned char b[8];
  for (int k = 0; k < t.size; ++k) b[k] = p[big ? t.size - 1 - k : k];
  switch (t.kind) {
    case Kind::floating:
      if (t.size == 4) {
        float f;
        std::memcpy(&f, b, 4);
        return f;
      } else {
        double d;
        std::memcpy(&d, b, 8);
        return d;
      }
    case Kind::unsigned_int: {
      std::uint64_t v = 0;
      for (int k = 0; k < t.size; ++k) v |= static_cast<std::uint64_t>(b[k]) << (8 * k);
      return static_cast<double>(v);
    }
    case Kind::signed_int: {
      std::uint64_t v = 0;
      for (int k = 0; k < t.size; ++k) v |= static_cast<std::uint64_t>(b[k]) << (8 * k);
      const int bits = 8 * t.size;
      const std::int64_t s =
          bits == 64 ? static_cast<std::int64_t>(v) : static_cast<std::int64_t>(v << (64 - bits)) >> (64 - bits);
      return static_cast<double>(s);
    }
  }
  return 0;
}

bool parse_number(const std::string& word, double& value) {
  if (word.empty()) return false;
  char* end = nullptr;
  value = std::strtod(word.c_str(), &end);
  return end && *end == '\0';
}

/// Which property of the vertex element is x, y, z (0, 1, 2); which list of the face element holds
/// the indices (3); else −1.
int role(const Element& e, const Property& p) {
  if (e.name == "vertex" && !p.list) {
    if (p.name == "x") return 0;
    if (p.name == "y") return 1;
    if (p.name == "z") return 2;
  }
  if (e.name == "face" && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) return 3;
  return -1;
}

/// One PLY file read line by line (the header, ASCII bodies) or as bytes (binary bodies).
class PlyReader {
 public:
  explicit PlyReader(const std::filesystem::path& path) : in_(path, std::ios::binary) {
    BP_CHECK(in_.good(), input, "mesh file cannot be opened for reading");
  }

  TriMesh read() {
    BP_CHECK(next_line() && line_ == "ply", input, "not a PLY file: the first line is not 'ply'");
    read_header();
    check_vertices();
    const bool ascii = format_ == "ascii";
    big_ = format_ == "binary_big_endian";
    if (!ascii) data_.assign(std::istreambuf_iterator<char>(in_), std::istreambuf_iterator<char>());
    for (const Element& e : elements_)
      for (std::uint64_t k = 0; k < e.count; ++k) read_element(e, k, ascii);
    return fan_mesh(xyz_, faces_);
  }

 private:
  bool next_line() {
    if (!std::getline(in_, line_)) return false;
    ++number_;
    if (!line_.empty() && line_.back() == '\r') line_.pop_back();
    return true;
  }

  void read_header() {
    for (;;) {
      BP_CHECK(next_line(), input, "malformed PLY: the header has no end_header");
      std::istringstream words(line_);
      std::string key;
      words >> key;
      if (key == "end_header") break;
      if (key.empty() || key == "comment" || key == "obj_info") continue;
      if (key == "format") {
        words >> format_;
        BP_CHECK(format_ == "ascii" || format_ == "binary_little_endian" || format_ == "binary_big_endian", input,
                 "malformed PLY: line " << number_ << ": unknown format '" << format_ << "'");
      } else if (key == "element") {
        elements_.push_back(element(words));
      } else if (key == "property") {
        BP_CHECK(!elements_.empty(), input, "malformed PLY: line " << number_ << ": a property before any element");
        elements_.back().properties.push_back(property(words));
      } else {
        BP_FAIL(input, "malformed PLY: line " << number_ << ": unknown header line '" << key << "'");
      }
    }
    BP_CHECK(!format_.empty(), input, "malformed PLY: no format line");
  }

  Element element(std::istringstream& words) const {
    Element e;
    std::string count;
    words >> e.name >> count;
    BP_CHECK(!e.name.empty() && !count.empty() && count.size() < 12 &&
                 count.find_first_not_of("0123456789") == std::string::npos,
             input, "malformed PLY: line " << number_ << ": an element needs a name and a count");
    e.count = std::stoull(count);
    return e;
  }

  Property property(std::istringstream& words) const {
    Property p;
    std::string type;
    words >> type;
    if (type == "list") {
      std::string count_type, item_type;
      words >> count_type >> item_type >> p.name;
      p.list = true;
      p.count = type_of(count_type);
      p.item = type_of(item_type);
      BP_CHECK(p.count.size > 0 && p.count.kind != Kind::floating && p.item.size > 0 && !p.name.empty(), input,
               "malformed PLY: line " << number_ << ": a list needs an integer count type, an item type and a name");
    } else {
      words >> p.name;
      p.item = type_of(type);
      BP_CHECK(p.item.size > 0 && !p.name.empty(), input,
               "malformed PLY: line " << number_ << ": unknown property type '" << type << "'");
    }
    return p;
  }

  /// The vertex element has x, y and z, and a count within reach of 32-bit indices.
  void check_vertices() {
    for (const Element& e : elements_)
      if (e.name == "vertex") {
        vertex_count_ = e.count;
        int found = 0;
        for (const Property& p : e.properties) found += role(e, p) >= 0 ? 1 : 0;
        BP_CHECK(found == 3, input, "malformed PLY: the vertex element needs x, y and z");
      }
    BP_CHECK(vertex_count_ > 0, input, "empty mesh: the PLY file has no vertices");
    BP_CHECK(vertex_count_ < (1ull << 31), input, "PLY file announces " << vertex_count_ << " vertices: too many");
  }

  /// One value of type t: the next word (ASCII) or the next bytes (binary).
  double value(const Type& t, bool ascii, std::istringstream& words, const Element& e, std::uint64_t k) {
    double v = 0;
    if (ascii) {
      std::string word;
      BP_CHECK(words >> word && parse_number(word, v), input,
               "malformed PLY: line " << number_ << ": fewer numbers than element '" << e.name << "' needs");
    } else {
      BP_CHECK(static_cast<std::size_t>(t.size) <= data_.size() - at_, input,
               "malformed PLY: the binary data ends in element '" << e.name << "' " << k << " of " << e.count);
      v = decode(data_.data() + at_, t, big_);
      at_ += static_cast<std::size_t>(t.size);
    }
    return v;
  }

  /// Element k of e: a vertex's x, y, z kept, a face's indices checked and kept, the rest read past.
  void read_element(const Element& e, std::uint64_t k, bool ascii) {
    std::istringstream words;
    if (ascii) {
      BP_CHECK(next_line(), input,
               "malformed PLY: the file ends in element '" << e.name << "' " << k << " of " << e.count);
      words.str(line_);
    }
    double point[3] = {0, 0, 0};
    for (const Property& p : e.properties) {
      const int r = role(e, p);
      if (!p.list) {
        const double v = value(p.item, ascii, words, e, k);
        if (r >= 0 && r < 3) point[r] = v;
        continue;
      }
      const double count = value(p.count, ascii, words, e, k);
      BP_CHECK(count >= 0 && count <= 1e6 && count == static_cast<double>(static_cast<std::uint64_t>(count)), input,
               "malformed PLY: element '" << e.name << "' " << k << ": a list of " << count << " items");
      std::vector<double> items;
      for (std::uint64_t i = 0; i < static_cast<std::uint64_t>(count); ++i)
        items.push_back(value(p.item, ascii, words, e, k));
      if (r != 3) continue;
      for (double index : items)
        BP_CHECK(index >= 0 && index < static_cast<double>(vertex_count_) &&
                     index == static_cast<double>(static_cast<std::uint64_t>(index)),
                 input,
                 "malformed PLY: face " << k << ": vertex index " << index << " out of range (" << vertex_count_
                                        << " vertices)");
      faces_.emplace_back(items.begin(), items.end());
    }
    if (e.name == "vertex") xyz_.insert(xyz_.end(), point, point + 3);
  }

  std::ifstream in_;
  std::string line_, format_;
  int number_ = 0;
  std::vector<Element> elements_;
  std::uint64_t vertex_count_ = 0;
  bool big_ = false;
  std::vector<unsigned char> data_;
  std::size_t at_ = 0;
  std::vector<double> xyz_;                      ///< vertices, 3 per vertex
  std::vector<std::vector<std::size_t>> faces_;  ///< vertex indices per face
};

}  // namespace

TriMesh read_ply(const std::filesystem::path& path) { return PlyReader(path).read(); }

}  // namespace blockplan
