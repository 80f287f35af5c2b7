// Wavefront OBJ text for a Mesh, in the subset the engine reads: v, vt, vn and triangular
// f v/vt/vn faces (1-based). Numbers are printed with a fixed precision ("%.6f", negative zero
// printed as zero) and identical attributes are written once, in order of first use, so the text
// is the same on every machine.
#pragma once

#include <string>

#include "mesh.hpp"

namespace assetgen {

std::string toObj(const Mesh& mesh);

}  // namespace assetgen
