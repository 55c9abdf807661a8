#pragma once
// A walk over a Part 10 file's elements up to the pixel data, before GDCM reads it: the
// distribution's GDCM asserts (aborting the process) on a file that ends inside its meta header
// or an element, so such a file must be recognised, and named, first. Private to the io module.
#include <filesystem>
#include <string>

namespace tfs::io_detail {

/// Empty when the file is not Part 10 (no "DICM" marker), uses the deflated syntax (not walked)
/// or holds every element it starts up to the pixel data; otherwise what is wrong, e.g.
/// "it ends inside element (0028,0010) at byte 912 of 900". Does not throw.
std::string dicomStructureProblem(const std::filesystem::path& path);

}  // namespace tfs::io_detail
