// Output files appear whole or not at all: written beside their place under a temporary name,
// then renamed over it, so an error midway (or a crash) leaves no empty or half-written plan.
#pragma once

#include <filesystem>
#include <string>

namespace blockplan {

/// Writes `content` to `file` atomically (a temporary file in the same directory, then rename).
/// Throws Error(input) naming the file when it cannot be written.
void write_file_atomically(const std::filesystem::path& file, const std::string& content);

/// `name` as a file name any file system takes: every character outside [A-Za-z0-9_.-] becomes
/// '_' (an empty or dot-leading result is the caller's to amend).
std::string file_safe_name(const std::string& name);

/// A CSV field: as it is, or in double quotes (quotes doubled) when it holds a comma, a quote or a
/// line break (RFC 4180).
std::string csv_field(const std::string& text);
/// Text inside a double-quoted Graphviz DOT string: quotes and backslashes escaped.
std::string dot_escaped(const std::string& text);

}  // namespace blockplan
