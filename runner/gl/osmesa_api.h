// Private to runner/: the OSMesa entry points, from libOSMesa opened at run time
// (runner/gl/shared_library.h), for the backend and for compile_and_link's contexts.
#pragma once

#include <GL/osmesa.h>

#include "report/diagnostic.h"

namespace shadecheck::runner {

struct OsmesaApi {
  decltype(&::OSMesaCreateContextAttribs) CreateContextAttribs = nullptr;
  decltype(&::OSMesaDestroyContext) DestroyContext = nullptr;
  decltype(&::OSMesaMakeCurrent) MakeCurrent = nullptr;
  decltype(&::OSMesaGetCurrentContext) GetCurrentContext = nullptr;
  decltype(&::OSMesaGetProcAddress) GetProcAddress = nullptr;
};

// Loads libOSMesa once per process; null, with a backend-context error, when it or one of its
// entry points is missing.
const OsmesaApi* osmesa_api(Diagnostics& diagnostics);

}  // namespace shadecheck::runner
