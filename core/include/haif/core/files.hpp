#pragma once
// File helpers. Every file haif writes goes through write_file_atomic, so a crash or a kill never
// leaves a half-written file behind: the content lands in a temporary file that is then renamed.
#include <string>
#include <string_view>

namespace haif {

void write_file_atomic(const std::string& path, std::string_view content);
// Throws FormatError("<path>: cannot open file") when it cannot be read.
std::string read_file(const std::string& path);
// Creates the directory and its parents; throws Error when that fails.
void ensure_directory(const std::string& path);
// Removes the temporary files write_file_atomic leaves behind when its process is killed
// (NAME.tmp.PID.N whose PID is no longer running) in `dir`, and in its sub-folders when
// `recursive`. Called by a command that holds the folder's OutputLock before it writes there.
// Returns how many it removed.
int remove_stale_temporaries(const std::string& dir, bool recursive);

}  // namespace haif
