// Private to runner/: OSMesa and libEGL are opened when the first backend is made, not linked
// into the executable. Linked, they load Mesa and LLVM into every process, which costs some
// 50 MB of resident memory and 30 ms at each start; the commands that never draw (lint,
// compile, reflect, port) and the check's parent then pay nothing for them.
#pragma once

#include <string>

namespace shadecheck::runner::gl {

// Opens the library with this soname once per process and keeps it open; nullptr when it
// cannot be opened, with dlerror's explanation in `error`.
void* open_shared_library(const char* soname, std::string& error);

// The address of `name` in a library open_shared_library returned; nullptr when it is absent.
void* find_symbol(void* library, const char* name);

// Fills `entry` with the function `name` of `library`; false when it is absent.
template <typename Function>
bool load_function(void* library, const char* name, Function& entry) {
  entry = reinterpret_cast<Function>(find_symbol(library, name));
  return entry != nullptr;
}

}  // namespace shadecheck::runner::gl
