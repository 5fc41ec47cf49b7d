// One table of names per enum: parsing, printing and the command line's choices read the same
// list, so that a value cannot be printable but not parseable, or offered but unknown. Each enum's
// header specialises EnumNames beside the enum:
//   template <> struct EnumNames<Units> {
//     static constexpr NameTable<Units, 3> table{"units", {{{Units::mm, "mm"}, …}}};
//   };
// and enum_name(Units::mm) == "mm", parse_enum<Units>("cm") == Units::cm, enum_names<Units>() lists them.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace blockplan {

namespace detail {
/// Throws Error(usage): "unknown <what> '<text>' (use a, b or c)".
[[noreturn]] void unknown_name(const char* what, const std::string& text, const std::vector<std::string>& names);
}  // namespace detail

template <typename Enum, std::size_t N>
struct NameTable {
  const char* what;  ///< what the names name, in a message: "units", "engine"
  std::array<std::pair<Enum, const char*>, N> entries;

  constexpr const char* name(Enum value) const {
    for (const auto& [v, n] : entries)
      if (v == value) return n;
    return "?";
  }
  Enum parse(const std::string& text) const {
    for (const auto& [v, n] : entries)
      if (text == n) return v;
    detail::unknown_name(what, text, names());
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& entry : entries) out.emplace_back(entry.second);
    return out;
  }
};

/// Specialised beside each enum with its `table`.
template <typename Enum>
struct EnumNames;

template <typename Enum>
constexpr const char* enum_name(Enum value) {
  return EnumNames<Enum>::table.name(value);
}
/// Throws Error(usage) naming the choices when `text` is none of them.
template <typename Enum>
Enum parse_enum(const std::string& text) {
  return EnumNames<Enum>::table.parse(text);
}
/// Every name, in the table's order: the command line's choices.
template <typename Enum>
std::vector<std::string> enum_names() {
  return EnumNames<Enum>::table.names();
}

}  // namespace blockplan
