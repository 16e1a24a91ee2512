#pragma once
// The documentation of the registered components, made from the registries themselves so that a
// new model, law or boundary type is documented by its registration: the Markdown key tables of
// docs/scenario.md (`wheelsoil info --keys-markdown`) and the plain listing of
// `wheelsoil info --models`.
#include <string>
#include <vector>

namespace wheelsoil {

// One generated block of docs/scenario.md, from its begin marker line to its end marker line.
struct GeneratedDocBlock {
  std::string name;  // e.g. "soil-models"
  std::string text;  // the Markdown, markers included, ending with a newline
};

// The blocks for [soil] (the models), [boundaries] (the boundary types and transmitting forms)
// and [contact] (the friction laws).
std::vector<GeneratedDocBlock> registry_markdown_blocks();
// All blocks, separated by blank lines: what `wheelsoil info --keys-markdown` prints.
std::string registry_markdown();
// The models, laws and boundary types with their keys, as plain text.
std::string registry_listing();

}  // namespace wheelsoil
