// libFuzzer harness: any bytes through the YAML reader (io::InputNode) and a walk of every node
// with the typed readers; only core::InputError may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/dimension.hpp"
#include "core/errors.hpp"
#include "io/input_node.hpp"

namespace {

void walk(const aspi::io::InputNode& node, int depth) {
  if (depth > 50) return;
  if (node.is_map()) {
    for (const std::string& key : node.keys()) {
      try {
        (void)node.quantity(key, aspi::core::dim::length);
      } catch (const aspi::core::InputError&) {
      }
      try {
        (void)node.number(key);
      } catch (const aspi::core::InputError&) {
      }
      try {
        (void)node.integer(key);
      } catch (const aspi::core::InputError&) {
      }
      if (node.has(key)) walk(node.at(key), depth + 1);
    }
  } else if (node.is_sequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) walk(node[i], depth + 1);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    walk(aspi::io::InputNode::from_string(text, "fuzz.yaml"), 0);
  } catch (const aspi::core::InputError&) {
  }
  return 0;
}
