#pragma once
// Writing an output file without destroying what it does not own.
//
// - A regular file (or a path that does not exist yet) is written to a unique temporary file in
//   its own folder and renamed over it: a reader never sees half a file, two writers at once
//   leave one whole file, and a failed write leaves the old file as it was.
// - A symbolic link is followed (to any depth) and the file it points to is written that way; the
//   link stays a link.
// - A FIFO, a character or block device, a socket, and "-" (standard output) are written
//   straight through: they are not ours to replace.
// - Every error (no space, an I/O error, a reader that closed the pipe, a folder in the way) is one
//   std::runtime_error naming the path, and no temporary file is left behind, also when the
//   process is stopped by SIGINT or SIGTERM (see installOutputCleanup).
#include <cstdio>
#include <functional>
#include <string>

namespace motorka {

// Writes into an open FILE*; returns an error text, empty on success.
using OutputWriter = std::function<std::string(std::FILE*)>;

void writeOutput(const std::string& path, const OutputWriter& write);
void writeTextOutput(const std::string& path, const std::string& text);

// "-": standard output.
bool isStandardOutput(const std::string& path);

// Installs once: SIGINT and SIGTERM remove the temporary files being written, then end the process
// as the signal would; SIGPIPE is ignored, so a closed pipe is an error (EPIPE) to report.
void installOutputCleanup();

}  // namespace motorka
