// Escaping of text for XML and HTML content and attribute values (SVG, VTU, reports).
#pragma once

#include <string>

namespace aspi::io {

/// `text` with & < > " ' replaced by their entities, safe in element content and in quoted
/// attribute values.
std::string xml_escape(const std::string& text);

}  // namespace aspi::io
