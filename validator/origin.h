// Reading a SourceOrigin: the place of a byte of a shader's text in the file it was written in.
// Shared by map_to_origin and the #include expansion, which builds origins.
#pragma once

#include <cstddef>
#include <string>

#include "validator/source.h"

namespace shadecheck::validator {

// Each line of the source's own file, one run a line: the origin of a text not yet moved.
SourceOrigin identity_origin(const SourceFile& source);

// The file, line and column the byte at `offset` was written at; line 0 for text of no file's.
struct Place {
  std::string file;
  int line = 0;
  int column = 0;
};
Place place_of(const SourceOrigin& origin, std::size_t offset);

}  // namespace shadecheck::validator
