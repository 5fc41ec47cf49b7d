#include "blockplan/cases.hpp"

namespace blockplan {

std::filesystem::path write_case(const std::filesystem::path& dir, const Case& c, const ProgressSink& progress) {
  return write_assembly(dir, c.name, c.units, c.parts, progress);
}

Assembly assembly_of(const Case& c, const LoadOptions& options) {
  return make_assembly(c.name, c.units, c.parts, options);
}

}  // namespace blockplan
