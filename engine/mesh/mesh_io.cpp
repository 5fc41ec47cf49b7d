#include "blockplan/mesh_io.hpp"

#include "obj_read.hpp"
#include "ply_read.hpp"
#include "stl_read.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>

#include "blockplan/error.hpp"
#include "mesh_writer_module.hpp"
#include "module.hpp"

namespace blockplan {
namespace fs = std::filesystem;
namespace {

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// Whether the bytes read as text: no NUL, and few control characters other than white space.
bool looks_like_text(const std::string& head) {
  std::size_t odd = 0;
  for (char ch : head) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == 0) return false;
    if (c < 0x20 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != '\v') ++odd;
  }
  return odd * 20 <= head.size();
}

/// What the first bytes of a text file say, for a message: its first line, cut short.
std::string first_line(const std::string& head) {
  std::string line = head.substr(0, head.find_first_of("\r\n"));
  if (line.size() > 40) line = line.substr(0, 40) + "…";
  return line;
}

/// Binary or ASCII, decided by the size the binary header's triangle count implies (SolidWorks
/// begins binary headers with "solid" too), then by whether the file is text at all. VTK reads a
/// short binary STL without complaint, as fewer triangles or garbage: the size is checked here.
void check_stl_kind(const fs::path& path) {
  const auto size = fs::file_size(path);
  std::ifstream in(path, std::ios::binary);
  std::string head(1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  std::uint32_t count = 0;
  if (head.size() >= 84) {
    std::copy_n(head.data() + 80, 4, reinterpret_cast<char*>(&count));
    if (size == 84 + 50ull * count) {  // a well-formed binary STL
      BP_CHECK(count > 0, input, "empty mesh: binary STL with no triangles");
      return;
    }
  }
  if (looks_like_text(head)) {
    const std::size_t start = head.find_first_not_of(" \t\r\n");
    BP_CHECK(start != std::string::npos && head.compare(start, 5, "solid") == 0, input,
             "not an STL file: text that does not begin with 'solid' (it begins '"
                 << first_line(head.substr(start == std::string::npos ? 0 : start)) << "')");
    return;  // ASCII STL: the reader says what is wrong inside
  }
  if (head.size() < 84) BP_FAIL(input, "truncated binary STL: " << size << " bytes, shorter than the 84-byte header");
  BP_FAIL(input, "truncated binary STL: header announces " << count << " triangles (" << 84 + 50ull * count
                                                           << " bytes), file has " << size << " bytes");
}

}  // namespace

bool is_mesh_file(const fs::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".stl" || ext == ".obj" || ext == ".ply";
}

TriMesh read_mesh(const fs::path& path) {
  try {
    std::error_code ec;
    BP_CHECK(fs::exists(path, ec), input, "mesh file not found");
    BP_CHECK(fs::is_regular_file(path, ec), input, "mesh path is not a regular file");
    BP_CHECK(is_mesh_file(path), input,
             "unsupported mesh format '" << path.extension().string() << "' (use .stl, .obj or .ply)");
    {
      std::ifstream probe(path, std::ios::binary);
      BP_CHECK(probe.good(), input, "mesh file cannot be opened for reading");
    }
    BP_CHECK(fs::file_size(path) > 0, input, "mesh file is empty");
    if (lower_extension(path) == ".stl") {
      check_stl_kind(path);
      return read_stl(path);
    }
    if (lower_extension(path) == ".ply") return read_ply(path);
    if (lower_extension(path) == ".obj") return read_obj(path);
    BP_FAIL(input, "unsupported mesh format '" << path.extension().string() << "'");
  } catch (Error& e) {
    throw e.with_file(path.string());
  }
}

void write_mesh(const fs::path& path, const TriMesh& mesh) {
  BP_CHECK(is_mesh_file(path), usage,
           "cannot write mesh format '" << path.extension().string() << "' (use .stl, .obj or .ply)");
  const auto writer = lower_extension(path) == ".obj" ? detail::MeshWriter::obj : detail::MeshWriter::vtk;
  detail::rethrow(detail::module<detail::MeshWriterModule>("mesh-writer").write(path, mesh, writer));
}

}  // namespace blockplan
