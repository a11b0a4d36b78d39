#pragma once
// Reading an input in one block: a regular file, a FIFO or pipe (`<(zcat f.gz)`,
// /dev/fd/N), or standard input ("-"). The whole content is copied into memory
// with read(2), so a file that shrinks while it is read gives a short text (the
// parser then reports the truncated line), never a bus error as a memory map
// would. A FIFO is opened without blocking (O_NONBLOCK) and checked with fstat
// before anything waits on it: with no writer it reads as empty.
#include <string>

namespace kt::io {

/// The name standard input is given as on the command line.
inline constexpr const char* kStdinName = "-";

/// The whole content of `path` ("-" is standard input). Throws kt::InputError
/// naming the path for a missing, unreadable or directory input.
std::string read_input_file(const std::string& path);

/// True when `path` is "-" or an existing non-directory (file, FIFO, device).
bool is_readable_input(const std::string& path);

}  // namespace kt::io
