#include "blockplan/error.hpp"
#include "blockplan/name_table.hpp"

namespace blockplan {

int exit_code(ErrorCategory category) {
  switch (category) {
    case ErrorCategory::usage:
      return 2;
    case ErrorCategory::input:
      return 3;
    case ErrorCategory::infeasible:
      return 4;
    case ErrorCategory::limit:
      return 5;
    case ErrorCategory::internal:
      return 70;
  }
  return 70;
}

const char* category_name(ErrorCategory category) {
  switch (category) {
    case ErrorCategory::usage:
      return "usage error";
    case ErrorCategory::input:
      return "input error";
    case ErrorCategory::infeasible:
      return "infeasible";
    case ErrorCategory::limit:
      return "limit exceeded";
    case ErrorCategory::internal:
      return "internal error";
  }
  return "internal error";
}

Error::Error(ErrorCategory category, std::string message, std::string file, std::string part)
    : std::runtime_error(compose(message, file, part)),
      category_(category),
      message_(std::move(message)),
      file_(std::move(file)),
      part_(std::move(part)) {}

Error& Error::with_file(const std::string& file) {
  if (file_.empty()) *this = Error(category_, message_, file, part_);
  return *this;
}

Error& Error::with_part(const std::string& part) {
  if (part_.empty()) *this = Error(category_, message_, file_, part);
  return *this;
}

std::string Error::compose(const std::string& message, const std::string& file, const std::string& part) {
  std::string out;
  if (!file.empty()) out += file + ": ";
  if (!part.empty()) out += "part '" + part + "': ";
  return out + message;
}

}  // namespace blockplan

namespace blockplan::detail {

void unknown_name(const char* what, const std::string& text, const std::vector<std::string>& names) {
  std::string choices;
  for (std::size_t k = 0; k < names.size(); ++k)
    choices += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k];
  BP_FAIL(usage, "unknown " << what << " '" << text << "' (use " << choices << ")");
}

}  // namespace blockplan::detail
