// The sources keep the house style: every C++ file under engine/, include/, apps/ and tests/ is as
// clang-format (with the repository's .clang-format) would write it, and no function of engine/ runs
// past 80 lines.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support.hpp"

namespace format_tests {  // the stages' tests share executables (tests/meson.build)

namespace fs = std::filesystem;

TEST_CASE("every C++ source is formatted as .clang-format says (clang-format --dry-run --Werror)") {
  const fs::path root = BLOCKPLAN_SOURCE_ROOT;
  REQUIRE(fs::exists(root / ".clang-format"));
  REQUIRE_MESSAGE(std::system("clang-format --version > /dev/null 2>&1") == 0,
                  "clang-format is not installed (scripts/bootstrap installs it)");
  std::vector<fs::path> sources;
  for (const char* dir : {"engine", "include", "apps", "tests"})
    for (const auto& entry : fs::recursive_directory_iterator(root / dir)) {
      const auto ext = entry.path().extension();
      if (entry.is_regular_file() && (ext == ".cpp" || ext == ".hpp")) sources.push_back(entry.path());
    }
  std::sort(sources.begin(), sources.end());
  REQUIRE(sources.size() > 100);
  const auto log = test::scratch("format") / "clang-format.txt";
  auto formatted = [&](const std::string& files) {
    return std::system(
               ("clang-format --style=file --dry-run --Werror " + files + " > '" + log.string() + "' 2>&1").c_str()) ==
           0;
  };
  // one clang-format for them all (a process per file took 19 s); file by file only to name the
  // ones that are not
  std::string all;
  for (const fs::path& source : sources) all += " '" + source.string() + "'";
  if (formatted(all)) return;
  for (const fs::path& source : sources) {
    CAPTURE(source.string());
    const bool clean = formatted("'" + source.string() + "'");
    const std::string complaint = clean ? "" : test::read_text(log);
    INFO(complaint);
    CHECK_MESSAGE(clean, "run clang-format -i on it");
  }
}

namespace {

/// The functions of a source longer than `most` lines, as "file:line name (N lines)": a definition
/// starts at a line indented by 0 or 2 (a free function, or a member defined in its class) that
/// opens a parameter list, its body at the first line within eight ending in '{', and it ends at the
/// '}' indented as it is (clang-format, checked above, lays every definition out so).
std::vector<std::string> long_functions(const fs::path& file, std::size_t most) {
  std::vector<std::string> lines;
  {
    std::istringstream in(test::read_text(file));
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  static const std::regex signature(
      R"(^( {0,2})(?!(if|for|while|switch|return|namespace|struct|class|enum|using|typedef|template|static_assert|TEST_CASE|BP_)\b)[A-Za-z_~][^;]*\()");
  auto ends_with = [](const std::string& s, char c) {
    const std::size_t last = s.find_last_not_of(' ');
    return last != std::string::npos && s[last] == c;
  };
  std::vector<std::string> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::smatch m;
    if (!std::regex_search(lines[i], m, signature) || ends_with(lines[i], ';')) continue;
    std::size_t open = i;
    // (a definition on one line, or a declaration, has no body to count)
    while (open < lines.size() && open < i + 8 && !ends_with(lines[open], '{') && !ends_with(lines[open], ';') &&
           !ends_with(lines[open], '}'))
      ++open;
    if (open == lines.size() || !ends_with(lines[open], '{')) continue;
    const std::string close = m[1].str() + "}";
    std::size_t end = open + 1;
    while (end < lines.size() && lines[end].rfind(close, 0) != 0) ++end;
    if (end - i + 1 > most)
      out.push_back(file.string() + ":" + std::to_string(i + 1) + " " + lines[i].substr(0, 60) + " (" +
                    std::to_string(end - i + 1) + " lines)");
    i = end;
  }
  return out;
}

}  // namespace

TEST_CASE("no function in engine/ is longer than 80 lines: each step of the pipeline is a unit of its own") {
  const fs::path root = BLOCKPLAN_SOURCE_ROOT;
  std::vector<std::string> found;
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root / "engine")) {
    const auto ext = entry.path().extension();
    if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
    ++files;
    for (std::string& f : long_functions(entry.path(), 80)) found.push_back(std::move(f));
  }
  REQUIRE(files > 100);
  for (const std::string& f : found) MESSAGE(f);
  CHECK(found.empty());
  // the counter itself: this file's long_functions is counted, and a 90-line body would be found
  const auto here = test::scratch("format") / "long.cpp";
  std::string body = "int f(int x) {\n";
  for (int k = 0; k < 90; ++k) body += "  x += " + std::to_string(k) + ";\n";
  body += "  return x;\n}\n";
  test::write_text(here, body);
  CHECK(long_functions(here, 80).size() == 1);
  CHECK(long_functions(here, 100).empty());
}

namespace {

/// The includes of a public header that are neither the standard library's, Eigen's nor another
/// public header: "file: #include <octomap/OcTree.h>".
std::vector<std::string> foreign_includes(const fs::path& header) {
  static const std::regex include(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  std::vector<std::string> out;
  std::istringstream in(test::read_text(header));
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, include)) continue;
    const std::string name = m[2].str();
    // the standard library's headers have no directory and no extension
    const bool standard = m[1] == "<" && name.find_first_of("/.") == std::string::npos;
    const bool ours = m[1] == "\"" && name.rfind("blockplan/", 0) == 0 && name.find("..") == std::string::npos;
    if (!standard && !ours && name.rfind("Eigen/", 0) != 0) out.push_back(header.filename().string() + ": " + line);
  }
  return out;
}

}  // namespace

TEST_CASE("public headers show no third-party library but Eigen: OctoMap, CGAL, Embree, OCCT, PCL stay inside") {
  const fs::path root = BLOCKPLAN_SOURCE_ROOT;
  std::vector<std::string> found;
  std::size_t headers = 0;
  for (const auto& entry : fs::directory_iterator(root / "include" / "blockplan")) {
    if (entry.path().extension() != ".hpp") continue;
    ++headers;
    for (std::string& f : foreign_includes(entry.path())) found.push_back(std::move(f));
  }
  REQUIRE(headers > 30);
  for (const std::string& f : found) MESSAGE(f);
  CHECK(found.empty());
  // the rule itself: a header that includes OctoMap, or reaches into the engine, is found
  const auto leaky = test::scratch("format") / "leaky.hpp";
  test::write_text(
      leaky,
      "#pragma once\n#include <vector>\n#include <Eigen/Core>\n#include \"blockplan/mesh.hpp\"\n"
      "#include <octomap/OcTree.h>\n#include \"../engine/voxel/label_grid.hpp\"\n#include <tiny_gltf.h>\n");
  CHECK(foreign_includes(leaky).size() == 3);
}

namespace {

/// The stages whose private headers the stage in `meson_build` (engine/<stage>/meson.build) puts on
/// its include path: the `<stage>_internals` dependencies it uses, not the one it declares.
std::set<std::string> internals_used(const fs::path& meson_build) {
  static const std::regex use(R"(\b([a-z]+)_internals\b(\s*=)?)");
  std::set<std::string> out;
  const std::string text = test::read_text(meson_build);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), use); it != std::sregex_iterator(); ++it)
    if (!(*it)[2].matched) out.insert((*it)[1].str());
  return out;
}

/// An engine file's includes that reach a folder by a relative path ("file: #include ...").
std::vector<std::string> relative_includes(const fs::path& file) {
  static const std::regex reach(R"(^\s*#\s*include\s*"\.\./)");
  std::vector<std::string> out;
  std::istringstream in(test::read_text(file));
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, reach)) out.push_back(file.filename().string() + ": " + line);
  return out;
}

}  // namespace

TEST_CASE("an engine stage includes another stage's private headers only where docs/ARCHITECTURE.md allows") {
  // The build holds the rule: a stage's library has on its include path its own folder and the
  // folders of the stages whose `<stage>_internals` it lists. This checks that the lists are the
  // layering of docs/ARCHITECTURE.md ("Folders and what each may include") and that no file walks
  // around them with a relative path.
  const std::map<std::string, std::set<std::string>> allowed{{"assembly", {"mesh", "embree", "voxel", "module"}},
                                                             {"contact", {"assembly", "mesh", "embree"}},
                                                             {"geometry", {"voxel", "embree", "mesh", "contact"}},
                                                             {"check", {"mesh"}},
                                                             {"removal", {"contact"}},
                                                             {"decompose", {"assembly", "contact"}},
                                                             {"mesh", {"module"}},
                                                             {"render", {"module"}}};
  const fs::path root = BLOCKPLAN_SOURCE_ROOT;
  std::vector<std::string> found;
  std::size_t stages = 0;
  for (const auto& entry : fs::directory_iterator(root / "engine")) {
    if (!entry.is_directory()) continue;
    const std::string stage = entry.path().filename().string();
    ++stages;
    const auto it = allowed.find(stage);
    const std::set<std::string> expected = it == allowed.end() ? std::set<std::string>{} : it->second;
    REQUIRE(fs::exists(entry.path() / "meson.build"));
    for (const std::string& used : internals_used(entry.path() / "meson.build"))
      if (!expected.count(used)) found.push_back(stage + "/meson.build uses " + used + "_internals");
  }
  CHECK(stages >= 14);
  for (const auto& entry : fs::recursive_directory_iterator(root / "engine")) {
    const auto ext = entry.path().extension();
    if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
    for (std::string& f : relative_includes(entry.path())) found.push_back(std::move(f));
  }
  for (const std::string& f : found) MESSAGE(f);
  CHECK(found.empty());
  // the rules themselves: a use is found, a declaration is not; a relative include is found
  const auto dir = test::scratch("format");
  test::write_text(dir / "meson.build", "x_internals = declare_dependency()\ndependencies : [voxel_internals, y]\n");
  CHECK(internals_used(dir / "meson.build") == std::set<std::string>{"voxel"});
  test::write_text(dir / "reach.cpp", "#include \"box_sweep.hpp\"\n#include \"../assembly/box_sweep.hpp\"\n");
  CHECK(relative_includes(dir / "reach.cpp").size() == 1);
}

}  // namespace format_tests
