// Shared by the runner tests: the chapter's cube seen from the samples' camera, and shaders.
#pragma once

#include <string>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "report/diagnostic.h"
#include "runner/backend.h"
#include "runner/draw_request.h"

namespace shadecheck::runner::testing {

// perspective(30, 1, 1, 100) * lookAt(3, 3, 7, 0, 0, 0, 0, 1, 0), as LightedCube sets it.
glm::mat4 cube_mvp();

// A vertex shader passing a_Color through v_Color and writing u_MvpMatrix * a_Position.
extern const char* const kPassVertex;

// A request for the red unit cube at 400x400 with kPassVertex, a_Position, a_Color and
// u_MvpMatrix bound, clear colour (0.1, 0.2, 0.3, 1).
DrawRequest cube_request(const std::string& fragment_source);

// True when some diagnostic has this rule and severity and its message contains `text`.
bool has(const Diagnostics& diagnostics, Severity severity, const std::string& rule,
         const std::string& text = "");

// All diagnostics, one per line, for failure messages.
std::string dump(const Diagnostics& diagnostics);

// One backend of `Kind` for a whole test suite: creating it (and its canaries) is the slow part.
template <BackendKind Kind>
class SuiteBackend : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Diagnostics diagnostics;
    backend_ = make_backend(Kind, diagnostics).release();
    ASSERT_NE(backend_, nullptr) << dump(diagnostics);
  }
  static void TearDownTestSuite() {
    delete backend_;
    backend_ = nullptr;
  }
  static inline Backend* backend_ = nullptr;
};

}  // namespace shadecheck::runner::testing
