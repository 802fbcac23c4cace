// Files appear whole or not at all: written under a unique temporary name in the same folder
// (random, made with O_CREAT | O_EXCL | O_NOFOLLOW as mkstemp does, so two hosts or containers on
// shared storage never share one),
// flushed to disk (fsync of the file, then of the folder after the rename), then renamed into
// place (atomic on one file system). A temporary is removed if the write fails, and on SIGINT
// or SIGTERM once install_temporary_cleanup() has run; SIGKILL leaves at most a temporary,
// `.NAME.XXXXXX.tmp`, which a later write of NAME removes once it is an hour old.
#pragma once
#include <functional>
#include <string>

namespace tsun {

// Calls write(temporary_path); if it returns normally, renames the result to `path`. If it
// throws, removes the temporary file and rethrows. The folder must exist; a folder tsun cannot
// write to, or a full disk, throws Failure naming the path.
void write_atomically(const std::string& path,
                      const std::function<void(const std::string&)>& write);

// Installs SIGINT and SIGTERM handlers that remove the temporaries being written, then end the
// process by the same signal (so the exit status says which). Once, from main.
void install_temporary_cleanup();

}  // namespace tsun
