#pragma once
#include <string>
#include <vector>

namespace cloglb::app {

// `cloglb dlvo CASE [--set key=value ...] [--out DIR]`: the case's particle-particle and
// particle-wall DLVO energy and force against the gap, as CSV and HDF5, the primary barrier and
// the secondary minimum of each, and a PNG like the reference study's Figure 3 (plot_dlvo.py,
// installed beside the binary).
int dlvo_command(const std::string& case_path, const std::vector<std::string>& sets,
                 std::string out);

}  // namespace cloglb::app
