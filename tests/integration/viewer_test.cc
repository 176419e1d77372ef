// The browser viewer (/viewer on the gateway's HTTP port) in a real headless Chromium against the
// real services: the page runs a grasp through POST /v1/grasp and POST /v1/scene, and its
// three.js scene then holds the object, the forbidden part F in red, the chosen hand and every
// particle. The page reports what its scene holds in <pre id="scene-state">; Chromium's
// --dump-dom returns it. A second run saves a screenshot, which must show F's red.
//
// Chromium is Debian's `chromium` (scripts/install-deps.sh), or $NEGRASP_CHROMIUM. The
// screenshot goes to $NEGRASP_VIEWER_SCREENSHOT (the docs/images picture was taken so), else to
// the test's temporary folder. Label `viewer`: ctest -L viewer.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/integration/cluster.h"

namespace negrasp {
namespace {

using ::testing::HasSubstr;

std::string Chromium() {
  if (const char* env = std::getenv("NEGRASP_CHROMIUM"); env != nullptr && *env) return env;
  return "/usr/bin/chromium";
}

// Runs headless Chromium on `url` with `mode` ("--dump-dom" or "--screenshot=FILE"); stdout.
std::string RunChromium(const std::string& url, const std::string& mode) {
  const std::string profile = absl::StrCat(::testing::TempDir(), "/chromium-profile-", getpid());
  // Software WebGL (SwiftShader): the test machines have no GPU. The virtual time budget stops
  // while the page's requests are in flight, so it only bounds the page's own work.
  const std::string command = absl::StrCat(
      "timeout 60 ", Chromium(),
      " --headless --no-sandbox --disable-dev-shm-usage --no-first-run --user-data-dir=", profile,
      " --use-angle=swiftshader --enable-unsafe-swiftshader --hide-scrollbars",
      " --window-size=1280,800 --virtual-time-budget=10000 ", mode, " '", url, "' 2>/dev/null");
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 65536> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  pclose(pipe);
  return out;
}

// The page's <pre id="scene-state"> as JSON (text in the dumped DOM is HTML-escaped).
nlohmann::json SceneState(const std::string& dom) {
  const std::string open = "<pre id=\"scene-state\">";
  const size_t begin = dom.find(open);
  if (begin == std::string::npos) return nullptr;
  const size_t end = dom.find("</pre>", begin);
  if (end == std::string::npos) return nullptr;
  const std::string text = absl::StrReplaceAll(
      dom.substr(begin + open.size(), end - begin - open.size()),
      {{"&quot;", "\""}, {"&lt;", "<"}, {"&gt;", ">"}, {"&nbsp;", " "}, {"&amp;", "&"}});
  return nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
}

const nlohmann::json* Mesh(const nlohmann::json& state, const std::string& name) {
  for (const nlohmann::json& m : state["meshes"]) {
    if (m.value("name", "") == name) return &m;
  }
  return nullptr;
}

class ViewerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    struct stat info;
    chromium_found_ = stat(Chromium().c_str(), &info) == 0;
    if (!chromium_found_) return;
    cluster_ = new testing::LocalCluster;
    start_ = cluster_->Start();
  }
  static void TearDownTestSuite() {
    delete cluster_;
    cluster_ = nullptr;
  }
  void SetUp() override {
    ASSERT_TRUE(chromium_found_) << Chromium() << " not found: install Debian's chromium "
                                 << "(scripts/install-deps.sh) or set NEGRASP_CHROMIUM";
    ASSERT_TRUE(start_.ok()) << start_;
  }

  static std::string Url(const std::string& query) {
    return absl::StrCat("http://127.0.0.1:", cluster_->gateway().metrics_port(), "/viewer?", query);
  }
  // The example mug, the handle forbidden, 8 particles, 10 steps, physics on.
  static std::string MugUrl() {
    return Url(
        "object=mug&instruction=Grasp%20the%20mug%20by%20the%20body%20but%20never%20touch%20the"
        "%20handle&mode=full&n=8&s=10&seed=1&validate=1&run=1");
  }

  static inline bool chromium_found_ = false;
  static inline testing::LocalCluster* cluster_ = nullptr;
  static inline absl::Status start_;
};

TEST_F(ViewerTest, SceneHoldsObjectForbiddenPartHandAndParticles) {
  const std::string dom = RunChromium(MugUrl(), "--dump-dom");
  EXPECT_THAT(dom, HasSubstr("<title>negrasp viewer: ok</title>"));
  const nlohmann::json state = SceneState(dom);
  ASSERT_TRUE(state.is_object()) << dom.substr(0, 2000);
  ASSERT_EQ(state.value("status", ""), "ok") << state.dump();
  EXPECT_TRUE(state.value("webgl", false));
  EXPECT_GE(state.value("frames", 0), 1) << "nothing was drawn";

  const nlohmann::json* body = Mesh(state, "object/mug_body");
  const nlohmann::json* handle = Mesh(state, "object/mug_handle (F)");
  const nlohmann::json* hand = Mesh(state, "hand");
  ASSERT_NE(body, nullptr) << state.dump();
  ASSERT_NE(handle, nullptr) << state.dump();
  ASSERT_NE(hand, nullptr) << state.dump();
  for (const nlohmann::json* m : {body, handle, hand}) {
    EXPECT_TRUE(m->value("inScene", false)) << m->dump();
    EXPECT_TRUE(m->value("visible", false)) << m->dump();
    EXPECT_GT(m->value("triangles", 0), 100) << m->dump();
  }
  // F red (hand::kForbiddenColour), and nothing else red.
  EXPECT_EQ((*handle)["colour"], nlohmann::json({0.86, 0.12, 0.12})) << handle->dump();
  EXPECT_NE((*body)["colour"], (*handle)["colour"]);
  EXPECT_NE((*hand)["colour"], (*handle)["colour"]);
  EXPECT_EQ(state.value("forbidden", 0), 1);
  EXPECT_EQ(state.value("hand", 0), 1);
  EXPECT_EQ(state.value("particles", 0), 8);  // N = 8, return_all_particles
  EXPECT_GT(state.value("forbiddenPoints", 0), 0);
  EXPECT_THAT(state.value("physics", ""), ::testing::AnyOf(HasSubstr("STABLE"), "unavailable"));
}

// The check above can fail: a grasp the gateway refuses leaves no object and no hand, and the
// page says why.
TEST_F(ViewerTest, RefusedGraspShowsTheErrorAndNoHand) {
  const std::string dom = RunChromium(
      Url("object=spaceship&instruction=Grasp%20the%20spaceship&n=4&s=4&run=1"), "--dump-dom");
  EXPECT_THAT(dom, HasSubstr("<title>negrasp viewer: error</title>"));
  const nlohmann::json state = SceneState(dom);
  ASSERT_TRUE(state.is_object()) << dom.substr(0, 2000);
  EXPECT_EQ(state.value("status", ""), "error");
  EXPECT_THAT(state.value("error", ""), HasSubstr("INVALID_ARGUMENT"));
  EXPECT_THAT(state.value("error", ""), HasSubstr("'spaceship' is not a built-in"));
  EXPECT_EQ(state.value("hand", -1), 0);
  EXPECT_EQ(state.value("object", -1), 0);
}

TEST_F(ViewerTest, ScreenshotShowsTheForbiddenPartInRed) {
  const char* env = std::getenv("NEGRASP_VIEWER_SCREENSHOT");
  const std::string path = env != nullptr && *env
                               ? std::string(env)
                               : absl::StrCat(::testing::TempDir(), "/negrasp-viewer.png");
  std::remove(path.c_str());
  RunChromium(MugUrl(), absl::StrCat("--screenshot=", path));
  int width = 0, height = 0, channels = 0;
  unsigned char* rgb = stbi_load(path.c_str(), &width, &height, &channels, 3);
  ASSERT_NE(rgb, nullptr) << "no screenshot at " << path;
  EXPECT_EQ(width, 1280);
  EXPECT_EQ(height, 800);
  // Pixels of F's red (lit, so a range) and of the hand's tan in the 3-D view (right of the panel).
  int red = 0, tan = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 340; x < width; ++x) {
      const unsigned char* p = rgb + 3 * (y * width + x);
      if (p[0] > 150 && p[1] < 110 && p[2] < 110) ++red;
      if (p[0] > 150 && p[1] > 100 && p[1] < p[0] - 25 && p[2] < p[1] - 15) ++tan;
    }
  }
  stbi_image_free(rgb);
  EXPECT_GT(red, 2000) << "F is not drawn red in " << path;
  EXPECT_GT(tan, 2000) << "the chosen hand is not drawn in " << path;
  std::printf("screenshot: %s (%d red and %d hand pixels)\n", path.c_str(), red, tan);
}

}  // namespace
}  // namespace negrasp
