#pragma once
// The folder a run writes into, checked before anything is computed.
#include <string>

namespace flexfly::io {

// Creates `dir` and its parents, checks that a file can be written in it, and removes the
// `.part` files that an interrupted run left there (in `dir` and two levels of sub-folders;
// only names of the kinds flexfly writes: .csv.part, .json.part, .vtp.part, ...). Throws
// InputError "cannot create output folder DIR: reason" (a file in the way, a read-only or
// virtual file system, a path under a regular file).
void prepare_output_folder(const std::string& dir);

}  // namespace flexfly::io
