// The input reference: every input schema of aspi as one Markdown text, and its copy in docs/.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/input_schema.hpp"

namespace aspi::report {

/// Every kind of input file aspi reads, in the reference's order: element-test cases, soil and
/// interface models, pipeline cases, calibration specs, probabilistic studies.
std::vector<const io::InputSchema*> input_schemas();

/// The schemas `ids` (all when empty) as Markdown, separated by blank lines: what `aspi keys`
/// prints. std::invalid_argument names an unknown id and the known ones.
std::string input_reference_markdown(const std::vector<std::string>& ids = {});

/// The marker lines around the generated reference in docs/input_reference.md.
inline const char* const kReferenceBegin = "<!-- BEGIN generated: aspi keys -->";
inline const char* const kReferenceEnd = "<!-- END generated: aspi keys -->";

/// The text between the line `kReferenceBegin` and the line `kReferenceEnd` of `document`
/// (exclusive, so it is the generated Markdown itself); nullopt when either is missing.
std::optional<std::string> generated_reference(const std::string& document);

/// `document` with the text between the markers replaced by `reference`; std::invalid_argument
/// when the markers are missing.
std::string with_generated_reference(const std::string& document, const std::string& reference);

}  // namespace aspi::report
