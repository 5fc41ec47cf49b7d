// Atomic output files and quoting for the text formats (file_write.hpp).
#include "blockplan/file_write.hpp"

#include <unistd.h>

#include <cctype>
#include <fstream>
#include <system_error>

#include "blockplan/error.hpp"

namespace blockplan {

void write_file_atomically(const std::filesystem::path& file, const std::string& content) {
  const std::filesystem::path temporary =
      file.parent_path() / ("." + file.filename().string() + ".tmp" + std::to_string(::getpid()));
  {
    std::ofstream out(temporary, std::ios::binary);
    BP_CHECK(out.good(), input, "cannot write " << file.string());
    out << content;
    out.close();
    if (!out.good()) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      BP_FAIL(input, "cannot write " << file.string());
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    BP_FAIL(input, "cannot write " << file.string() << ": " << error.message());
  }
}

std::string file_safe_name(const std::string& name) {
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ? c : '_';
  return out;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string dot_escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out;
}

}  // namespace blockplan
