#include "blockplan/error.hpp"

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
