// Pipeline case reader, the solver: `petsc_options:` (PETSc options the case carries).
#include <cctype>
#include <string>

#include "cases/pipeline_case_parts.hpp"

namespace aspi::cases {

void read_petsc_options(const io::InputNode& root, pipeline::PipelineSetup& s) {
  const auto node = root.find("petsc_options");
  if (!node) return;
  if (!node->is_map())
    root.fail("petsc_options",
              "must be a mapping of PETSc option names (without '-') to values, e.g. "
              "{snes_rtol: 1e-8, snes_linesearch_type: bt}");
  for (const std::string& name : node->keys()) {
    bool ok = !name.empty() && name[0] != '-';
    for (const char ch : name)
      ok = ok && (std::islower(static_cast<unsigned char>(ch)) ||
                  std::isdigit(static_cast<unsigned char>(ch)) || ch == '_');
    if (!ok)
      node->fail(name,
                 "a PETSc option name has lower-case letters, digits and '_' only, "
                 "without the leading '-' (e.g. snes_max_it)");
    const auto value = node->find(name);  // empty (null) for a flag
    if (value && !value->is_scalar())
      node->fail(name, "must be a single value (or empty for a flag)");
    s.petsc_options.emplace_back(name, value ? value->as_text() : std::string());
  }
}

}  // namespace aspi::cases
