#include "runner/gl/shared_library.h"

#include <dlfcn.h>

#include <map>
#include <mutex>

namespace shadecheck::runner::gl {

namespace {
std::mutex g_mutex;
std::map<std::string, void*, std::less<>> g_open;
}  // namespace

void* open_shared_library(const char* soname, std::string& error) {
  const std::lock_guard lock(g_mutex);
  if (auto it = g_open.find(soname); it != g_open.end()) return it->second;
  // RTLD_LOCAL: OSMesa and libEGL both export gl* entry points, and neither may resolve the
  // other's; every GL function is reached through the context's GetProcAddress instead.
  void* library = ::dlopen(soname, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* why = ::dlerror();
    error = why != nullptr ? why : "unknown dlopen failure";
    return nullptr;
  }
  g_open.emplace(soname, library);
  return library;
}

void* find_symbol(void* library, const char* name) { return ::dlsym(library, name); }

}  // namespace shadecheck::runner::gl
