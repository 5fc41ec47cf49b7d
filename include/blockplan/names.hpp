// Names are data: whatever bytes a file name or a CAD label holds, a part's name is valid UTF-8,
// so that plan.json, the viewer and every report can carry it.
#pragma once

#include <string>

namespace blockplan {

/// Whether the bytes are well-formed UTF-8 (no overlong forms, no surrogates, nothing above U+10FFFF).
bool valid_utf8(const std::string& bytes);
/// The bytes as they are if they are UTF-8; otherwise read as Latin-1 (ISO 8859-1, what old CAD
/// systems and Windows file names in code page 1252 mostly are) and written as UTF-8.
std::string utf8_name(const std::string& bytes);

}  // namespace blockplan
