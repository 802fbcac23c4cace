// Files appear whole or not at all: written under a temporary name in the same folder, then
// renamed into place (atomic on one file system). A crash leaves at most a temporary file.
#pragma once
#include <functional>
#include <string>

namespace tsun {

// Calls write(temporary_path); if it returns normally, renames the result to `path`. If it
// throws, removes the temporary file and rethrows. The folder must exist.
void write_atomically(const std::string& path,
                      const std::function<void(const std::string&)>& write);

}  // namespace tsun
