// docs/scenario.md and the scenario reader agree: every key documented in a table row
// "| `section.key` | meaning | unit | default | allowed |" is accepted by parse_scenario with its
// documented default (or example) and appears in the `inputs` echo, a documented default equals
// the value the reader uses when the key is absent, and every key of the `inputs` echo of an
// empty scenario, with each registered model and friction law, is documented. The key tables of
// the registered models, laws and boundary types are the text the registries generate
// (`wheelsoil info --keys-markdown`), so a new model without its documentation fails here.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "material/model_registry.hpp"
#include "scenario/input_error.hpp"
#include "scenario/registry_docs.hpp"
#include "scenario/scenario.hpp"
#include "wheel/friction_law.hpp"

namespace wheelsoil {
namespace {

struct DocumentedKey {
  std::string key;    // dotted: section.key or section.sub.key
  std::string value;  // TOML literal from the default column
  bool is_default;    // the value is the documented default (else an example)
  int line;
  // The --set that chooses the model or law whose table holds the key ("" for other keys):
  // a generated table follows a line "`model = "sls"`: ...".
  std::string prerequisite;
  bool required = false;  // "required (e.g. `value`)": no default; every key of its block needs it
};

// The --set assignments that a key of `keys` needs: its chooser and the examples of the required
// keys of the same block.
std::vector<std::string> prerequisites(const DocumentedKey& k, const std::vector<DocumentedKey>& keys) {
  std::vector<std::string> pre;
  if (k.prerequisite.empty()) return pre;
  pre.push_back(k.prerequisite);
  for (const DocumentedKey& other : keys)
    if (other.required && other.prerequisite == k.prerequisite && other.key != k.key)
      pre.push_back(other.key + "=" + other.value);
  return pre;
}

std::string docs_text() {
  std::ifstream in(std::string(WHEELSOIL_SOURCE_DIR) + "/docs/scenario.md");
  EXPECT_TRUE(in) << "docs/scenario.md not found";
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The cells after the key of a row "| `a.b` | ... |"; "\\|" is a '|' inside a cell.
std::vector<std::string> cells_of(const std::string& rest) {
  std::vector<std::string> cells(1);
  for (std::size_t k = 0; k < rest.size(); ++k) {
    if (rest[k] == '\\' && k + 1 < rest.size() && rest[k + 1] == '|')
      cells.back() += rest[++k];
    else if (rest[k] == '|')
      cells.emplace_back();
    else
      cells.back() += rest[k];
  }
  return cells;
}

std::vector<DocumentedKey> documented_keys() {
  std::istringstream in(docs_text());
  // A key row: "| `a.b` | ... |" with exactly five cells.
  const std::regex row(R"(^\|\s*`([A-Za-z0-9_]+(\.[A-Za-z0-9_]+)+)`\s*\|(.*)\|\s*$)");
  // "`model = "sls"`: ..." chooses for the keys of its section; "`wheel.motion = "gear"`: ..."
  // (or "`domain.follow_wheel = true`: ...") names the key in full.
  const std::regex chooser(R"re(^`([A-Za-z0-9_.]+) = ("[^"]+"|true|false)`:.*)re");
  std::vector<DocumentedKey> keys;
  std::string selector, chosen;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    std::smatch m;
    if (line.rfind("#", 0) == 0 || line.rfind("<!-- end ", 0) == 0) selector.clear();
    if (std::regex_match(line, m, chooser)) selector = m[1].str(), chosen = m[2].str();
    if (!std::regex_match(line, m, row)) continue;
    const std::vector<std::string> cells = cells_of(m[3].str());
    EXPECT_EQ(cells.size(), 4u) << "docs/scenario.md:" << n << ": expected 5 cells: " << line;
    if (cells.size() != 4u) continue;
    std::string def = cells[2];
    def.erase(0, def.find_first_not_of(' '));
    const std::size_t open = def.find('`'),
                      close = open == std::string::npos ? open : def.find('`', open + 1);
    EXPECT_NE(close, std::string::npos)
        << "docs/scenario.md:" << n << ": no `value` in the default column";
    if (close == std::string::npos) continue;
    const std::string key = m[1].str();
    const std::string prerequisite =
        selector.empty() ? ""
        : selector.find('.') != std::string::npos
            ? selector + "=" + chosen
            : key.substr(0, key.find('.')) + "." + selector + "=" + chosen;
    keys.push_back({key, def.substr(open + 1, close - open - 1), open == 0, n, prerequisite,
                    def.rfind("required", 0) == 0});
  }
  return keys;
}

const nlohmann::json* find(const nlohmann::json& inputs, const std::string& dotted) {
  const nlohmann::json* j = &inputs;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', start);
    const std::string part =
        dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!j->is_object() || !j->contains(part)) return nullptr;
    j = &(*j)[part];
    if (dot == std::string::npos) return j;
    start = dot + 1;
  }
}

bool same_value(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    return std::abs(x - y) <= 1e-12 * std::max({1.0, std::abs(x), std::abs(y)});
  }
  if (a.is_array() && b.is_array()) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
      if (!same_value(a[k], b[k])) return false;
    return true;
  }
  return a == b;
}

// The TOML text that sets `dotted` to `value`: "[section]\nkey = value\n".
std::string toml_for(const std::string& dotted, const std::string& value) {
  const std::size_t dot = dotted.rfind('.');
  return "[" + dotted.substr(0, dot) + "]\n" + dotted.substr(dot + 1) + " = " + value + "\n";
}

TEST(ScenarioDocs, EveryDocumentedKeyIsReadAndEchoed) {
  const std::vector<DocumentedKey> keys = documented_keys();
  ASSERT_GE(keys.size(), 60u) << "the key tables of docs/scenario.md were not found";
  std::set<std::string> seen;
  for (const DocumentedKey& k : keys) {
    SCOPED_TRACE("docs/scenario.md:" + std::to_string(k.line) + ": " + k.key + " = " + k.value);
    EXPECT_TRUE(seen.insert(k.key + " " + k.prerequisite).second) << "documented twice";
    const std::vector<std::string> pre = prerequisites(k, keys);
    Scenario with, without;
    try {
      with = parse_scenario(toml_for(k.key, k.value), "docs.toml", pre);
      if (!k.required) without = parse_scenario("", "docs.toml", pre);  // a required key has no default
    } catch (const InputError& e) {
      ADD_FAILURE() << "refused: " << e.what();
      continue;
    }
    const nlohmann::json* echoed = find(with.inputs, k.key);
    ASSERT_NE(echoed, nullptr) << "not in the inputs echo: " << with.inputs.dump();
    if (!k.is_default) continue;
    // The documented default is the reader's: the echo is the same with the key as without it.
    if (const nlohmann::json* fallback = find(without.inputs, k.key)) {
      EXPECT_TRUE(same_value(*echoed, *fallback))
          << "documented default " << echoed->dump() << ", reader's " << fallback->dump();
    }
  }
}

void collect_keys(const nlohmann::json& j, const std::string& prefix,
                  std::vector<std::string>& out) {
  for (const auto& [key, value] : j.items()) {
    const std::string dotted = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object())
      collect_keys(value, dotted, out);
    else
      out.push_back(dotted);
  }
}

TEST(ScenarioDocs, EveryEchoedKeyIsDocumented) {
  std::set<std::string> documented;
  for (const DocumentedKey& k : documented_keys()) documented.insert(k.key);
  ASSERT_FALSE(documented.empty());
  std::vector<std::string> echoed;
  // An empty scenario, and the optional sections, models and laws that an empty one leaves out.
  collect_keys(parse_scenario("", "docs.toml").inputs, "", echoed);
  for (const std::string& model : constitutive_models().names())
    collect_keys(parse_scenario("", "docs.toml", {"soil.model=\"" + model + "\""}).inputs, "",
                 echoed);
  for (const std::string& law : friction_laws().names())
    collect_keys(parse_scenario("", "docs.toml", {"contact.law=\"" + law + "\""}).inputs, "",
                 echoed);
  collect_keys(parse_scenario("[boundaries.surface_load]\npressure = 1e3\n", "docs.toml").inputs,
               "", echoed);
  collect_keys(parse_scenario("", "docs.toml",
                              {"wheel.motion=gear", "gear.sprung_mass=1e4", "gear.strut.stroke=0.4",
                               "gear.strut.piston_area=0.01", "gear.strut.air_pressure=4e6",
                               "gear.strut.air_volume=0.008", "gear.strut.orifice_area=2e-4"})
                   .inputs,
               "", echoed);
  EXPECT_GE(echoed.size(), 60u);
  for (const std::string& key : echoed)
    EXPECT_TRUE(documented.count(key)) << key << " is echoed but not documented";
}

TEST(ScenarioDocs, TheKeyTablesOfTheRegistriesAreTheGeneratedText) {
  const std::string docs = docs_text();
  const std::vector<GeneratedDocBlock> blocks = registry_markdown_blocks();
  ASSERT_EQ(blocks.size(), 3u);
  for (const GeneratedDocBlock& b : blocks)
    EXPECT_NE(docs.find(b.text), std::string::npos)
        << "docs/scenario.md lacks the generated block '" << b.name << "' or holds an old one: "
        << "run /usr/bin/python3 scripts/update_scenario_docs.py (it pastes the blocks of `wheelsoil "
           "info --keys-markdown`):\n"
        << b.text;
  // No generated block that the registries no longer make.
  std::size_t begins = 0;
  for (std::size_t at = 0; (at = docs.find("<!-- generated by", at)) != std::string::npos; ++at)
    ++begins;
  EXPECT_EQ(begins, blocks.size());
}

}  // namespace
}  // namespace wheelsoil
