#include "stl_read.hpp"

#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "blockplan/error.hpp"

namespace blockplan {

TriMesh read_stl(const std::filesystem::path& path) {
  const auto size = std::filesystem::file_size(path);
  std::ifstream in(path, std::ios::binary);
  BP_CHECK(in.good(), input, "mesh file cannot be opened for reading");
  std::vector<double> xyz;
  std::array<char, 84> header{};
  in.read(header.data(), header.size());
  std::uint32_t count = 0;
  if (in.gcount() == 84) std::memcpy(&count, header.data() + 80, 4);
  if (in.gcount() == 84 && size == 84 + 50ull * count) {
    BP_CHECK(count > 0, input, "empty mesh: binary STL with no triangles");
    std::vector<char> data(50ull * count);
    in.read(data.data(), static_cast<std::streamsize>(data.size()));
    BP_CHECK(static_cast<std::size_t>(in.gcount()) == data.size(), input, "binary STL could not be read to its end");
    xyz.reserve(9ull * count);
    for (std::uint32_t t = 0; t < count; ++t)
      for (int k = 0; k < 9; ++k) {
        float f;  // little-endian IEEE floats, after the 12-byte normal
        std::memcpy(&f, data.data() + 50ull * t + 12 + 4 * k, 4);
        xyz.push_back(f);
      }
  } else {
    in.clear();
    in.seekg(0);
    std::string word;
    BP_CHECK(in >> word && word == "solid", input,
             "not an STL file: neither a binary STL of the size its header announces nor ASCII starting with 'solid'");
    std::getline(in, word);  // the solid's name
    while (in >> word) {
      if (word == "vertex") {
        for (int k = 0; k < 3; ++k) {
          std::string number;
          char* end = nullptr;
          BP_CHECK(in >> number, input, "ASCII STL ends inside a vertex");
          const double v = std::strtod(number.c_str(), &end);
          BP_CHECK(end && *end == '\0', input,
                   "ASCII STL: '" << number << "' is not a coordinate (vertex " << xyz.size() / 3 << ")");
          xyz.push_back(v);
        }
      } else if (word == "endsolid") {
        break;
      } else if (word != "facet" && word != "normal" && word != "outer" && word != "loop" && word != "endloop" &&
                 word != "endfacet") {
        // facet normals' numbers follow "normal"; anything else is not STL
        char* end = nullptr;
        std::strtod(word.c_str(), &end);
        BP_CHECK(end && *end == '\0', input, "ASCII STL: unexpected word '" << word.substr(0, 40) << "'");
      }
      BP_CHECK(xyz.size() <= 9ull * 50'000'000, input, "ASCII STL with more than 50 million triangles");
    }
    BP_CHECK(xyz.size() % 9 == 0, input, "ASCII STL: " << xyz.size() / 3 << " vertices do not make whole triangles");
    BP_CHECK(!xyz.empty(), input, "empty mesh: ASCII STL with no triangles");
  }
  TriMesh mesh;
  const auto vertices = static_cast<Eigen::Index>(xyz.size() / 3);
  mesh.vertices.resize(vertices, 3);
  mesh.triangles.resize(vertices / 3, 3);
  for (Eigen::Index v = 0; v < vertices; ++v) {
    mesh.vertices.row(v) << xyz[static_cast<std::size_t>(3 * v)], xyz[static_cast<std::size_t>(3 * v + 1)],
        xyz[static_cast<std::size_t>(3 * v + 2)];
    mesh.triangles(v / 3, v % 3) = static_cast<int>(v);
  }
  return mesh;
}

}  // namespace blockplan
