// docs/scenario.md and the scenario reader agree: every key documented in a table row
// "| `section.key` | meaning | unit | default | allowed |" is accepted by parse_scenario with its
// documented default (or example) and appears in the `inputs` echo, a documented default equals
// the value the reader uses when the key is absent, and every key of the `inputs` echo of an
// empty scenario is documented.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"

namespace wheelsoil {
namespace {

struct DocumentedKey {
  std::string key;    // dotted: section.key or section.sub.key
  std::string value;  // TOML literal from the default column
  bool is_default;    // the value is the documented default (else an example)
  int line;
};

std::vector<DocumentedKey> documented_keys() {
  std::ifstream in(std::string(WHEELSOIL_SOURCE_DIR) + "/docs/scenario.md");
  EXPECT_TRUE(in) << "docs/scenario.md not found";
  // A key row: "| `a.b` | ... |" with exactly five cells.
  const std::regex row(R"(^\|\s*`([A-Za-z0-9_]+(\.[A-Za-z0-9_]+)+)`\s*\|(.*)\|\s*$)");
  std::vector<DocumentedKey> keys;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    std::smatch m;
    if (!std::regex_match(line, m, row)) continue;
    std::vector<std::string> cells;
    const std::string rest = m[3].str();
    std::size_t start = 0;
    for (std::size_t bar; (bar = rest.find('|', start)) != std::string::npos; start = bar + 1)
      cells.push_back(rest.substr(start, bar - start));
    cells.push_back(rest.substr(start));
    EXPECT_EQ(cells.size(), 4u) << "docs/scenario.md:" << n << ": expected 5 cells: " << line;
    if (cells.size() != 4u) continue;
    std::string def = cells[2];
    def.erase(0, def.find_first_not_of(' '));
    const std::size_t open = def.find('`'),
                      close = open == std::string::npos ? open : def.find('`', open + 1);
    EXPECT_NE(close, std::string::npos)
        << "docs/scenario.md:" << n << ": no `value` in the default column";
    if (close == std::string::npos) continue;
    keys.push_back({m[1].str(), def.substr(open + 1, close - open - 1), open == 0, n});
  }
  return keys;
}

// Other keys a documented key needs (the model's own keys).
std::vector<std::string> prerequisites(const std::string& key) {
  if (key == "soil.E") return {"soil.model=\"elastic\""};
  return {};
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
    EXPECT_TRUE(seen.insert(k.key).second) << "documented twice";
    const std::vector<std::string> pre = prerequisites(k.key);
    Scenario with, without;
    try {
      with = parse_scenario(toml_for(k.key, k.value), "docs.toml", pre);
      without = parse_scenario("", "docs.toml", pre);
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
  // An empty scenario, and the optional sections and models that an empty one leaves out.
  collect_keys(parse_scenario("", "docs.toml").inputs, "", echoed);
  collect_keys(parse_scenario("", "docs.toml", {"soil.model=\"elastic\""}).inputs, "", echoed);
  collect_keys(parse_scenario("[boundaries.surface_load]\npressure = 1e3\n", "docs.toml").inputs,
               "", echoed);
  EXPECT_GE(echoed.size(), 60u);
  for (const std::string& key : echoed)
    EXPECT_TRUE(documented.count(key)) << key << " is echoed but not documented";
}

}  // namespace
}  // namespace wheelsoil
