// blockplan-cases --out DIR: writes the analytic fixtures to DIR/fixtures/<name>/ and the paper's
// products to DIR/<name>/ (assembly.json + meshes/*.stl). The committed data/ comes from
// `build/apps/blockplan-cases --out data`.
#include <CLI/CLI.hpp>
#include <iostream>

#include "blockplan/cases.hpp"
#include "blockplan/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Write blockplan's fixtures and the paper's products as assembly.json + STL meshes"};
  std::string out = "data";
  app.add_option("--out,-o", out, "data directory (fixtures go to <out>/fixtures)");
  CLI11_PARSE(app, argc, argv);
  try {
    const std::filesystem::path root(out);
    for (const auto& c : blockplan::fixtures::all())
      std::cout << blockplan::write_case(root / "fixtures" / c.name, c).string() << "  " << c.description << "\n";
    for (const auto& c : blockplan::products::all())
      std::cout << blockplan::write_case(root / c.name, c).string() << "  " << c.description << "\n";
  } catch (const blockplan::Error& e) {
    std::cerr << "blockplan-cases: " << blockplan::category_name(e.category()) << ": " << e.what() << "\n";
    return blockplan::exit_code(e.category());
  }
  return 0;
}
