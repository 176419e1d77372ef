#pragma once
// Test-only: reads a tab-separated table of services/parser/testdata. Blank lines and lines
// starting with '#' are skipped; a row without exactly `columns` fields is a test failure.
//
//   for (const std::vector<std::string>& f : ReadTestTable("rule_table.tsv", 5)) ...

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "absl/strings/str_split.h"
#include "common/testing/source_dir.h"

namespace negrasp::parser {

inline std::string TestDataPath(const std::string& file_name) {
  return negrasp::testing::SourceDir() + "/services/parser/testdata/" + file_name;
}

inline std::vector<std::vector<std::string>> ReadTestTable(const std::string& file_name,
                                                           size_t columns) {
  std::ifstream in(TestDataPath(file_name));
  EXPECT_TRUE(in.good()) << "cannot read " << TestDataPath(file_name);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields = absl::StrSplit(line, '\t');
    if (fields.size() != columns) {
      ADD_FAILURE() << file_name << ": bad row: " << line;
      continue;
    }
    rows.push_back(std::move(fields));
  }
  return rows;
}

}  // namespace negrasp::parser
