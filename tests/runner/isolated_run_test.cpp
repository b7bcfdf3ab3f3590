// Draws in child processes (runner/isolated_run.h): both OSMesa drivers from one process, and
// each way a child can fail. A binary of its own because run_isolated needs a caller that has
// made no GL context, and the other runner binaries make theirs at start-up. The one test here
// that makes an in-process context is declared last and marks it; isolated tests after it (a
// shuffled run) skip rather than fork from a process holding llvmpipe's threads.
#include <dirent.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <iostream>

#include <gtest/gtest.h>

#include "runner/backend.h"
#include "runner/frame_codec.h"
#include "runner/isolated_run.h"
#include "support.h"

namespace shadecheck::runner {
namespace {

using testing::dump;
using testing::has;

bool g_made_gl_context = false;

#define REQUIRE_NO_GL_CONTEXT() \
  if (g_made_gl_context) GTEST_SKIP() << "this process already made a GL context (shuffled order)"

const char* const kHalfColour =
    "#version 100\nprecision mediump float;\nvarying vec4 v_Color;\n"
    "void main() { gl_FragColor = v_Color * 0.5; }\n";

// Sets the children's fault hook for one test, and always clears it again.
class ScopedFault {
 public:
  explicit ScopedFault(const char* spec) { setenv("SHADECHECK_TEST_CHILD_FAULT", spec, 1); }
  ~ScopedFault() { unsetenv("SHADECHECK_TEST_CHILD_FAULT"); }
  ScopedFault(const ScopedFault&) = delete;
  ScopedFault& operator=(const ScopedFault&) = delete;
};

int open_descriptors() {
  int n = 0;
  if (DIR* dir = opendir("/proc/self/fd")) {
    while (readdir(dir) != nullptr) ++n;
    closedir(dir);
  }
  return n;
}

// Every child reaped and every pipe closed: nothing of a run outlives it.
void expect_nothing_left_over(int descriptors_before) {
  errno = 0;
  EXPECT_EQ(waitpid(-1, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
  EXPECT_EQ(open_descriptors(), descriptors_before);
}

// The default limits, but in an AddressSanitizer build (the asan preset) with 60 s instead of 5 s
// per request: there make_backend alone (LLVM compiling the canaries through ASan's allocator)
// can take several seconds on a loaded machine, and a timeout is not what these tests are about.
IsolationLimits test_limits() {
  IsolationLimits limits;
  if constexpr (kAddressSanitizerBuild) limits.timeout_seconds = 60.0;
  return limits;
}

IsolatedResult run_one(BackendKind kind, const DrawRequest& request,
                       const IsolationLimits& limits = test_limits()) {
  auto results = run_isolated(kind, {request}, limits);
  EXPECT_EQ(results.size(), 1u);
  return std::move(results.at(0));
}

TEST(FrameCodec, RoundTripsAFrameBitForBit) {
  Diagnostics diagnostics;
  diagnostics.warning("a.frag", 3, 7, "backend-unused-input", "attribute 'a_Normal' is not used");
  FrameResult frame;
  frame.width = 2;
  frame.height = 1;
  frame.rgba = {0.1F, -0.0F, 1e-40F, 3.5F, std::numeric_limits<float>::infinity(),
                0.0F, 1.0F,  0.25F};
  frame.varyings = {{"gl_Position", 4, {1, 2, 3, 4}}, {"v_Color", 2, {5, 6}}};
  frame.first_frame_ms = 12.5;
  frame.frame_ms = 0.75;
  const std::string stream = wire::encode_result(diagnostics, frame);
  std::string error;
  const auto messages = wire::split_messages(stream, error);
  ASSERT_TRUE(messages) << error;
  ASSERT_EQ(messages->size(), 1u);
  const auto decoded = wire::decode_result(messages->at(0).payload);
  ASSERT_TRUE(decoded && decoded->frame);
  EXPECT_EQ(std::memcmp(decoded->frame->rgba.data(), frame.rgba.data(),
                        frame.rgba.size() * sizeof(float)),
            0);
  EXPECT_EQ(decoded->frame->varying("v_Color")->values, (std::vector<float>{5, 6}));
  EXPECT_EQ(decoded->frame->first_frame_ms, 12.5);
  ASSERT_EQ(decoded->diagnostics.items().size(), 1u);
  EXPECT_EQ(decoded->diagnostics.items()[0].column, 7);
  EXPECT_TRUE(has(decoded->diagnostics, Severity::Warning, "backend-unused-input", "a_Normal"));
}

TEST(FrameCodec, RefusesTruncatedAndGarbledStreams) {
  const std::string stream = wire::encode_result(Diagnostics{}, FrameResult{});
  std::string error;
  for (std::size_t cut = 1; cut < stream.size(); ++cut)
    EXPECT_FALSE(wire::split_messages(std::string_view(stream).substr(0, cut), error)) << cut;
  EXPECT_FALSE(wire::split_messages(std::string(9, '\x7f'), error));
  EXPECT_NE(error.find("unknown message kind"), std::string::npos) << error;
  // A length field claiming more floats than there are bytes must fail, not allocate.
  std::string bogus = wire::encode_result(Diagnostics{}, std::nullopt);
  const auto messages = wire::split_messages(bogus, error);
  ASSERT_TRUE(messages);
  std::string payload(messages->at(0).payload);
  payload[0] = '\xff';  // diagnostics count
  EXPECT_FALSE(wire::decode_result(payload));
  EXPECT_FALSE(wire::decode_info("short"));
}

TEST(RunIsolated, BothDriversRunInOneProcess) {
  REQUIRE_NO_GL_CONTEXT();
  const auto request = testing::cube_request(kHalfColour);
  const IsolatedResult llvmpipe = run_one(BackendKind::Llvmpipe, request);
  const IsolatedResult softpipe = run_one(BackendKind::Softpipe, request);
  for (const IsolatedResult* r : {&llvmpipe, &softpipe}) {
    ASSERT_EQ(r->status, RunStatus::Ok) << dump(r->diagnostics);
    ASSERT_TRUE(r->frame && r->info);
    EXPECT_EQ(r->frame->pixel(200, 200), (std::array<float, 4>{0.5F, 0.0F, 0.0F, 0.5F}));
    EXPECT_EQ(r->frame->pixel(0, 0), (std::array<float, 4>{0.1F, 0.2F, 0.3F, 1.0F}));
    std::cout << r->info->renderer << ": " << r->wall_ms << " ms for one isolated request\n";
  }
  EXPECT_NE(llvmpipe.info->renderer.find("llvmpipe"), std::string::npos) << llvmpipe.info->renderer;
  EXPECT_NE(softpipe.info->renderer.find("softpipe"), std::string::npos) << softpipe.info->renderer;
}

TEST(RunIsolated, CompileErrorIsFailed) {
  REQUIRE_NO_GL_CONTEXT();
  const auto r = run_one(BackendKind::Llvmpipe,
                         testing::cube_request("#version 100\nvoid main() { gl_FragColor = ; }\n"));
  EXPECT_EQ(r.status, RunStatus::Failed);
  EXPECT_FALSE(r.frame);
  EXPECT_TRUE(r.info);
  EXPECT_TRUE(has(r.diagnostics, Severity::Error, "backend-compile")) << dump(r.diagnostics);
}

TEST(RunIsolated, EndlessLoopTimesOut) {
  REQUIRE_NO_GL_CONTEXT();
  // WebGL-legal (constant bounds), seeded from a varying so nothing folds: 10^9 sin() per
  // fragment; llvmpipe takes about 9 s for it on the cube. Three nested loops, because on
  // Mesa 22.3 a single loop bounded by 10^9 comes out of llvmpipe at once, without iterating.
  const auto request = testing::cube_request(
      "#version 100\nprecision highp float;\nvarying vec4 v_Color;\nvoid main() {\n  float acc = "
      "v_Color.r;\n"
      "  for (int i = 0; i < 1000; i++)\n    for (int j = 0; j < 1000; j++)\n"
      "      for (int k = 0; k < 1000; k++) acc += sin(acc);\n  gl_FragColor = vec4(acc);\n}\n");
  const int descriptors = open_descriptors();
  const auto r = run_one(BackendKind::Llvmpipe, request,
                         IsolationLimits{1.0, IsolationLimits{}.address_space_bytes, 1});
  expect_nothing_left_over(descriptors);
  EXPECT_EQ(r.status, RunStatus::Timeout) << dump(r.diagnostics);
  EXPECT_TRUE(has(r.diagnostics, Severity::Error, "backend-timeout", "1 s")) << dump(r.diagnostics);
  EXPECT_GE(r.wall_ms, 1000.0);
  EXPECT_LT(r.wall_ms, 2000.0);
}

TEST(RunIsolated, AbortIsCrashedAndKeepsTheBackendInfo) {
  REQUIRE_NO_GL_CONTEXT();
  const ScopedFault fault("abort");
  const auto r = run_one(BackendKind::Llvmpipe, testing::cube_request(kHalfColour));
  EXPECT_EQ(r.status, RunStatus::Crashed);
  EXPECT_TRUE(has(r.diagnostics, Severity::Error, "backend-crashed", "SIGABRT"))
      << dump(r.diagnostics);
  ASSERT_TRUE(r.info);  // sent before the draw, so it survives the crash
  EXPECT_NE(r.info->renderer.find("llvmpipe"), std::string::npos);
  EXPECT_FALSE(r.frame);
}

TEST(RunIsolated, SegfaultIsCrashed) {
  REQUIRE_NO_GL_CONTEXT();
  const ScopedFault fault("segv");
  const auto r = run_one(BackendKind::Softpipe, testing::cube_request(kHalfColour));
  EXPECT_EQ(r.status, RunStatus::Crashed);
  EXPECT_TRUE(has(r.diagnostics, Severity::Error, "backend-crashed", "SIGSEGV"))
      << dump(r.diagnostics);
}

TEST(RunIsolated, FailedAllocationIsOutOfMemory) {
  REQUIRE_NO_GL_CONTEXT();
  const ScopedFault fault("oom");
  const auto r = run_one(BackendKind::Llvmpipe, testing::cube_request(kHalfColour));
  if constexpr (kAddressSanitizerBuild) {
    // ASan's operator new reports a failed allocation and ends the process (status 1) without
    // reaching the new-handler, and its children run without an address-space limit
    // (docs/sanitizers.md): a crash, not out-of-memory, but never a lost result.
    EXPECT_EQ(r.status, RunStatus::Crashed) << dump(r.diagnostics);
    EXPECT_TRUE(has(r.diagnostics, Severity::Error, "backend-crashed", "exited with status 1"))
        << dump(r.diagnostics);
    return;
  }
  EXPECT_EQ(r.status, RunStatus::OutOfMemory) << dump(r.diagnostics);
  EXPECT_TRUE(has(r.diagnostics, Severity::Error, "backend-out-of-memory", "4096 MiB"))
      << dump(r.diagnostics);
}

// A sanitizer report in a child is not lost: the child's stderr is the caller's, so the report
// reaches it, and the status it exits with makes the draw Crashed, saying where to look.
TEST(RunIsolated, ASanitizerReportInAChildIsCrashedAndShown) {
  if constexpr (!kAddressSanitizerBuild)
    GTEST_SKIP() << "needs the asan preset (docs/sanitizers.md)";
  REQUIRE_NO_GL_CONTEXT();
  const ScopedFault fault("heap-overflow");
  ::testing::internal::CaptureStderr();
  const auto r = run_one(BackendKind::Llvmpipe, testing::cube_request(kHalfColour));
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(r.status, RunStatus::Crashed) << dump(r.diagnostics);
  EXPECT_TRUE(has(r.diagnostics, Severity::Error, "backend-crashed",
                  "see the sanitizer's report on stderr"))
      << dump(r.diagnostics);
  EXPECT_NE(err.find("ERROR: AddressSanitizer: heap-buffer-overflow"), std::string::npos) << err;
  EXPECT_NE(err.find("runner/isolated_child.cpp"), std::string::npos)
      << err;  // with the child's stack
}

TEST(RunIsolated, TruncatedResultsAreCrashed) {
  REQUIRE_NO_GL_CONTEXT();
  const ScopedFault fault("truncate");
  const auto r = run_one(BackendKind::Llvmpipe, testing::cube_request(kHalfColour));
  EXPECT_EQ(r.status, RunStatus::Crashed);
  EXPECT_TRUE(has(r.diagnostics, Severity::Error, "backend-crashed", "incomplete or garbled"))
      << dump(r.diagnostics);
}

TEST(RunIsolated, OneCrashLeavesTheOtherResults) {
  REQUIRE_NO_GL_CONTEXT();
  const ScopedFault fault("segv:1");
  const auto request = testing::cube_request(kHalfColour);
  const int descriptors = open_descriptors();
  const auto results =
      run_isolated(BackendKind::Llvmpipe, {request, request, request}, test_limits());
  expect_nothing_left_over(descriptors);
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(results[0].status, RunStatus::Ok) << dump(results[0].diagnostics);
  EXPECT_EQ(results[1].status, RunStatus::Crashed) << dump(results[1].diagnostics);
  EXPECT_EQ(results[2].status, RunStatus::Ok) << dump(results[2].diagnostics);
  EXPECT_EQ(results[2].frame->pixel(200, 200), (std::array<float, 4>{0.5F, 0.0F, 0.0F, 0.5F}));
}

TEST(RunIsolated, SharedChildStillConfinesACrash) {
  REQUIRE_NO_GL_CONTEXT();
  const ScopedFault fault("segv:1");
  const std::vector<DrawRequest> requests(4, testing::cube_request(kHalfColour));
  IsolationLimits limits = test_limits();
  limits.requests_per_child = 4;
  const auto results = run_isolated(BackendKind::Llvmpipe, requests, limits);
  ASSERT_EQ(results.size(), 4u);
  for (std::size_t i : {0u, 2u, 3u}) {  // 2 and 3 ran in a second child
    EXPECT_EQ(results[i].status, RunStatus::Ok) << i << ": " << dump(results[i].diagnostics);
    ASSERT_TRUE(results[i].frame);
    EXPECT_EQ(results[i].frame->pixel(200, 200), (std::array<float, 4>{0.5F, 0.0F, 0.0F, 0.5F}));
  }
  EXPECT_EQ(results[1].status, RunStatus::Crashed);
  EXPECT_TRUE(results[1].info);
  EXPECT_TRUE(has(results[1].diagnostics, Severity::Error, "backend-crashed", "SIGSEGV"))
      << dump(results[1].diagnostics);
}

// A child apiece or one child for all the requests: the same frames either way.
TEST(RunIsolated, RequestsPerChildGiveTheSameFrames) {
  REQUIRE_NO_GL_CONTEXT();
  const std::vector<DrawRequest> requests(2, testing::cube_request(kHalfColour));
  for (BackendKind kind : {BackendKind::Llvmpipe, BackendKind::Softpipe}) {
    std::vector<std::vector<float>> frames[2];
    for (std::size_t per_child : {std::size_t{1}, std::size_t{2}}) {
      IsolationLimits limits = test_limits();
      limits.requests_per_child = per_child;
      for (const IsolatedResult& r : run_isolated(kind, requests, limits)) {
        ASSERT_EQ(r.status, RunStatus::Ok) << dump(r.diagnostics);
        frames[per_child - 1].push_back(r.frame->rgba);
      }
    }
    ASSERT_EQ(frames[0].size(), 2u);
    EXPECT_EQ(frames[0], frames[1]) << to_string(kind);
  }
}

TEST(RunIsolated, EglRunsTheSameWay) {
  REQUIRE_NO_GL_CONTEXT();
  if (!backend_available(BackendKind::Egl)) GTEST_SKIP() << "built without libEGL";
  const auto r = run_one(BackendKind::Egl, testing::cube_request(kHalfColour));
  if (r.status == RunStatus::Failed && !r.info)
    GTEST_SKIP() << "no surfaceless EGL display: " << dump(r.diagnostics);
  ASSERT_EQ(r.status, RunStatus::Ok) << dump(r.diagnostics);
  EXPECT_EQ(r.frame->pixel(200, 200), (std::array<float, 4>{0.5F, 0.0F, 0.0F, 0.5F}));
}

// Last: it makes a GL context in this process, after which run_isolated may not be called.
TEST(RunIsolated, MatchesAnInProcessDraw) {
  REQUIRE_NO_GL_CONTEXT();
  auto request = testing::cube_request(kHalfColour);
  request.captured_varyings = {"v_Color"};
  const auto isolated = run_one(BackendKind::Llvmpipe, request);
  ASSERT_EQ(isolated.status, RunStatus::Ok) << dump(isolated.diagnostics);
  g_made_gl_context = true;
  Diagnostics diagnostics;
  const auto backend = make_backend(BackendKind::Llvmpipe, diagnostics);
  ASSERT_NE(backend, nullptr) << dump(diagnostics);
  const auto local = backend->draw(request, diagnostics);
  ASSERT_TRUE(local) << dump(diagnostics);
  const FrameResult& remote = *isolated.frame;
  ASSERT_EQ(remote.rgba.size(), local->rgba.size());
  EXPECT_EQ(std::memcmp(remote.rgba.data(), local->rgba.data(), local->rgba.size() * sizeof(float)),
            0);
  ASSERT_EQ(remote.varyings.size(), local->varyings.size());
  for (std::size_t i = 0; i < local->varyings.size(); ++i) {
    EXPECT_EQ(remote.varyings[i].name, local->varyings[i].name);
    EXPECT_EQ(remote.varyings[i].values, local->varyings[i].values);
  }
  EXPECT_EQ(isolated.info->renderer, backend->info().renderer);
  EXPECT_EQ(isolated.info->fragment.mediump_mantissa_bits,
            backend->info().fragment.mediump_mantissa_bits);
}

}  // namespace
}  // namespace shadecheck::runner
