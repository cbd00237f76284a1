// The tab-separated tables a UI script's `dump-table TITLE PATH` writes (header row first), as
// read back by the table checkers (table_check, forced_table_check).
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace bhadyn::test_support {

// Rows of cells; empty when the file cannot be read.
inline std::vector<std::vector<std::string>> read_tsv(const char* path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, '\t'))
      cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

// Index of the first header cell equal to `title` (or, with prefix_only, starting with it);
// -1 when there is none.
inline int header_column(const std::vector<std::string>& header, const std::string& title,
                         bool prefix_only = false) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (prefix_only ? header[i].rfind(title, 0) == 0 : header[i] == title) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

}  // namespace bhadyn::test_support
