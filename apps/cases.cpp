// blockplan-cases --out DIR: writes every built-in fixture as DIR/<name>/assembly.json + meshes.
// The committed copies under data/fixtures/ come from `blockplan-cases --out data/fixtures`.
#include <CLI/CLI.hpp>
#include <iostream>

#include "blockplan/error.hpp"
#include "blockplan/fixtures.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Write blockplan's analytic fixtures as assembly.json + STL meshes"};
  std::string out = "data/fixtures";
  app.add_option("--out,-o", out, "output directory (one folder per fixture)");
  CLI11_PARSE(app, argc, argv);
  try {
    for (const auto& f : blockplan::fixtures::all()) {
      const auto file = blockplan::write_assembly(std::filesystem::path(out) / f.name, f.name, f.units, f.parts);
      std::cout << file.string() << "  " << f.description << "\n";
    }
  } catch (const blockplan::Error& e) {
    std::cerr << "blockplan-cases: " << blockplan::category_name(e.category()) << ": " << e.what() << "\n";
    return blockplan::exit_code(e.category());
  }
  return 0;
}
