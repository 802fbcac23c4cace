// Checks made on output paths before any work starts, so a bad path fails at once (exit 2)
// and nothing is half-written.
#pragma once
#include <string>
#include <vector>

namespace tsun {

// The folder of `path` must exist. `what` names the path in the error ("output").
void check_folder(const std::string& path, const char* what);

// `output` must not be one of `inputs` (the same file by any name).
void refuse_to_overwrite(const std::string& output, const std::vector<std::string>& inputs);

}  // namespace tsun
