#pragma once
// The inputs of `kicktrack analyze`: folders expanded into the recordings in them.
#include <string>
#include <vector>

namespace kt::app {

/// Each input folder becomes the recordings directly inside it (a visible regular file
/// named *.csv, *.txt, *.tsv, *.dat, *.hex or *.log, any case), sorted by name
/// (kt::InputError for a folder that cannot be listed or holds none). Returns
/// true when any input was a folder (the output is then one folder per recording).
bool expand_folders(std::vector<std::string>& inputs);

}  // namespace kt::app
