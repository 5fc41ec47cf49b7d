// The one exception type of blockplan, and the CHECK macro that raises it.
//
// Every failure the engine can explain carries a category (which becomes the CLI's exit code), the
// file and the part it concerns when known, and a one-line message. The CLI prints
// "blockplan: <category>: <file>: part '<part>': <message>" and exits with exit_code(category).
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace blockplan {

enum class ErrorCategory {
  usage,       ///< the command line is wrong
  input,       ///< a file or its content is wrong
  infeasible,  ///< the input is valid but the request has no answer (e.g. no disassembly)
  limit,       ///< the request exceeds a limit (key range, memory budget); the message says what fits
  internal,    ///< a bug in blockplan
};

/// Process exit codes, one per category; 0 is success. Listed in the README and docs/guide.md.
int exit_code(ErrorCategory category);
const char* category_name(ErrorCategory category);

class Error : public std::runtime_error {
 public:
  Error(ErrorCategory category, std::string message, std::string file = {}, std::string part = {});

  ErrorCategory category() const { return category_; }
  const std::string& file() const { return file_; }
  const std::string& part() const { return part_; }
  const std::string& message() const { return message_; }

  /// Fills in the file or part when a caller higher up knows it and the thrower did not.
  Error& with_file(const std::string& file);
  Error& with_part(const std::string& part);

 private:
  static std::string compose(const std::string& message, const std::string& file, const std::string& part);
  ErrorCategory category_;
  std::string message_;
  std::string file_;
  std::string part_;
};

}  // namespace blockplan

/// BP_CHECK(condition, category, streamed message): throws blockplan::Error when condition is false.
/// Example: BP_CHECK(n > 0, input, "mesh has no triangles");
#define BP_CHECK(condition, category, message)                                                \
  do {                                                                                        \
    if (!(condition)) {                                                                       \
      std::ostringstream bp_check_stream_;                                                    \
      bp_check_stream_ << message;                                                            \
      throw ::blockplan::Error(::blockplan::ErrorCategory::category, bp_check_stream_.str()); \
    }                                                                                         \
  } while (false)

#define BP_FAIL(category, message) BP_CHECK(false, category, message)
