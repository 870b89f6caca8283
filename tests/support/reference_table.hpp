#pragma once
// The rows of a table in validation/reference/ (comment lines starting with '#' and the header
// line skipped), each split at commas. Tests that read one define CLOGLB_REFERENCE_DIR.
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace cloglb::testing {

inline std::vector<std::vector<std::string>> reference_rows(const std::string& file) {
  std::ifstream in(std::string(CLOGLB_REFERENCE_DIR) + "/" + file);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace cloglb::testing
