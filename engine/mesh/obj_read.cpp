#include "obj_read.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "blockplan/error.hpp"
#include "fan_mesh.hpp"

namespace blockplan {

TriMesh read_obj(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  BP_CHECK(in.good(), input, "mesh file cannot be opened for reading");
  std::vector<double> xyz;
  std::vector<std::vector<std::size_t>> faces;
  std::string line;
  long long number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "v") {
      for (int k = 0; k < 3; ++k) {
        std::string word;
        char* end = nullptr;
        BP_CHECK(words >> word, input, "OBJ line " << number << ": a vertex needs three coordinates");
        xyz.push_back(std::strtod(word.c_str(), &end));
        BP_CHECK(end && *end == '\0', input,
                 "OBJ line " << number << ": '" << word.substr(0, 40) << "' is not a coordinate");
      }
    } else if (key == "f") {
      std::vector<std::size_t> corners;
      std::string corner;
      while (words >> corner) {
        char* end = nullptr;
        const long long index = std::strtoll(corner.c_str(), &end, 10);
        BP_CHECK(end != corner.c_str() && (*end == '\0' || *end == '/'), input,
                 "OBJ line " << number << ": '" << corner.substr(0, 40) << "' is not a vertex index");
        const long long vertices = static_cast<long long>(xyz.size() / 3);
        const long long resolved = index < 0 ? vertices + index : index - 1;  // 1-based; negative: from the end
        BP_CHECK(index != 0 && resolved >= 0 && resolved < vertices, input,
                 "OBJ line " << number << ": vertex index " << index << " out of range (" << vertices
                             << " vertices so far)");
        corners.push_back(static_cast<std::size_t>(resolved));
      }
      BP_CHECK(corners.size() >= 3, input, "OBJ line " << number << ": a face needs three corners");
      faces.push_back(std::move(corners));
    }
    BP_CHECK(xyz.size() <= 3ull * 100'000'000, input, "OBJ file with more than 100 million vertices");
  }
  BP_CHECK(!xyz.empty(), input, "mesh file could not be parsed, or is empty: no vertices read");
  return fan_mesh(xyz, faces);
}

}  // namespace blockplan
