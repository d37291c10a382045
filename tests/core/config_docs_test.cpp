// docs/config.md's key table and the schema (src/core/config_keys.cpp) agree: every key is
// documented once with the schema's type, and every documented key exists. A row may stand for
// several keys with an upper-case placeholder segment (realtime.THREAD.cpu).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "lins/core/config_schema.hpp"
#include "tests/support/shared_data.hpp"

namespace lins {
namespace {

struct DocRow {
  std::string key;   ///< as written, may hold a placeholder segment
  std::string type;  ///< the type column
  int line = 0;
};

std::vector<DocRow> documented_keys() {
  std::istringstream in(test::read_file(std::filesystem::path(LINS_SOURCE_DIR) / "docs/config.md"));
  const std::regex row(R"(^\| ([a-zA-Z0-9_]+(?:\.[a-zA-Z0-9_]+)+) \| ([^|]*) \|)");
  std::vector<DocRow> rows;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::smatch m;
    if (std::regex_search(line, m, row)) rows.push_back({m[1].str(), m[2].str(), n});
  }
  return rows;
}

/// "realtime.THREAD.cpu" matches "realtime.output.cpu": an all-upper-case segment is any segment.
bool matches(const std::string& pattern, std::string_view key) {
  std::string re;
  std::istringstream parts(pattern);
  std::string seg;
  while (std::getline(parts, seg, '.')) {
    if (!re.empty()) re += "\\.";
    const bool placeholder = std::all_of(seg.begin(), seg.end(), [](char c) {
      return (c >= 'A' && c <= 'Z') || c == '_';
    });
    re += placeholder ? std::string("[a-z0-9_]+") : seg;
  }
  return std::regex_match(std::string(key), std::regex(re));
}

TEST(ConfigDocs, EveryKeyIsDocumentedOnceWithItsType) {
  const std::vector<DocRow> rows = documented_keys();
  ASSERT_GT(rows.size(), 50U) << "docs/config.md has no key table";
  for (const auto& key : config::config_keys()) {
    std::vector<const DocRow*> found;
    for (const DocRow& r : rows) {
      if (matches(r.key, key.name)) found.push_back(&r);
    }
    ASSERT_EQ(found.size(), 1U) << key.name << " is documented " << found.size()
                                << " times in docs/config.md";
    EXPECT_EQ(found[0]->type, key.type)
        << key.name << ": docs/config.md line " << found[0]->line << " says type '"
        << found[0]->type << "', the schema '" << key.type << "'";
  }
}

TEST(ConfigDocs, EveryDocumentedKeyExists) {
  for (const DocRow& r : documented_keys()) {
    bool exists = false;
    for (const auto& key : config::config_keys()) exists = exists || matches(r.key, key.name);
    EXPECT_TRUE(exists) << "docs/config.md line " << r.line << " documents '" << r.key
                        << "', which the schema does not have";
  }
}

}  // namespace
}  // namespace lins
