// The names of the build's output: a block's folder, a robot system's folder and a job's
// files are made of user's names (block, robot system and section ids), and must stay in
// their folder and fit the file system that holds it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace weldc {

// A file name made of a user's name (a section or block id): letters, digits, '-', '_'
// and '.' kept, anything else '_', never starting with '.', so a name cannot leave its
// folder or hide in it.
std::string file_stem(std::string_view name);

// The longest file name and path the file system holding a folder takes (POSIX's minimums
// where it will not say): a longer one would fail the block's whole write.
struct NameLimits {
  size_t name = 255;
  size_t path = 4095;
};
NameLimits name_limits(const std::string& dir);

// A name in a message: its start and its end (a file's extension), when it is too long to
// print whole.
std::string shortened(const std::string& name);

}  // namespace weldc
