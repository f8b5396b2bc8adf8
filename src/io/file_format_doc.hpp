#pragma once
// docs/file-format.md, generated (`capsim file-format-doc`): the hand-written
// prose of docs/file-format.md.in with its tables of observable columns,
// summary.json keys and species codes filled in from their declarations
// (io/observable_columns.hpp, analysis/summary_keys.hpp, particles/).
#include <string>

namespace capsim {

std::string file_format_markdown();

}  // namespace capsim
