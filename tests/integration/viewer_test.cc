// The browser viewer (/viewer on the gateway's HTTP port) in a real headless Chromium against the
// real services: the page runs a grasp through POST /v1/grasp and POST /v1/scene, and its
// three.js scene then holds the object, the forbidden part F in red, the chosen hand and every
// particle. The page reports what its scene holds in <pre id="scene-state"> and sets
// document.title when the grasp is shown; the test drives Chromium through its DevTools protocol
// (--remote-debugging-pipe), waits for the title, reads the state and takes a screenshot, which
// must show F's red. (--dump-dom with --virtual-time-budget does not wait for the page's fetches
// reliably: it sometimes dumps the page mid-grasp.)
//
// Chromium is Debian's `chromium` (scripts/install-deps.sh), or $NEGRASP_CHROMIUM. The
// screenshot goes to $NEGRASP_VIEWER_SCREENSHOT (the docs/images picture was taken so), else to
// the test's temporary folder. Label `viewer`: ctest -L viewer.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stb/stb_image.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/escaping.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/integration/cluster.h"

namespace negrasp {
namespace {

using ::testing::HasSubstr;

std::string ChromiumPath() {
  if (const char* env = std::getenv("NEGRASP_CHROMIUM"); env != nullptr && *env) return env;
  return "/usr/bin/chromium";
}

// Headless Chromium driven over --remote-debugging-pipe: commands are NUL-terminated JSON
// written to the browser's fd 3, replies and events NUL-terminated JSON read from its fd 4.
// Not thread-safe.
class Chromium {
 public:
  Chromium() = default;
  Chromium(const Chromium&) = delete;
  Chromium& operator=(const Chromium&) = delete;
  ~Chromium() {
    if (pid_ <= 0) return;
    (void)Call("Browser.close", nlohmann::json::object(), "", std::chrono::seconds(5));
    for (int i = 0; i < 50 && waitpid(pid_, nullptr, WNOHANG) == 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    close(to_browser_);
    close(from_browser_);
    std::error_code ignored;
    std::filesystem::remove_all(profile_, ignored);
  }

  absl::Status Start() {
    int in[2], out[2];  // in: we write, the browser reads (its fd 3); out: the reverse (fd 4)
    if (pipe(in) != 0 || pipe(out) != 0) return absl::InternalError("pipe failed");
    profile_ = absl::StrCat(::testing::TempDir(), "/negrasp-chromium-profile-", getpid());
    // Software WebGL (SwiftShader): the test machines have no GPU.
    std::vector<std::string> args = {ChromiumPath(),
                                     "--headless",
                                     "--no-sandbox",
                                     "--disable-dev-shm-usage",
                                     "--no-first-run",
                                     "--user-data-dir=" + profile_,
                                     "--use-angle=swiftshader",
                                     "--enable-unsafe-swiftshader",
                                     "--hide-scrollbars",
                                     "--remote-debugging-pipe",
                                     "about:blank"};
    pid_ = fork();
    if (pid_ < 0) return absl::InternalError("fork failed");
    if (pid_ == 0) {
      const int r = fcntl(in[0], F_DUPFD, 10), w = fcntl(out[1], F_DUPFD, 10);
      dup2(r, 3);
      dup2(w, 4);
      const int null = open("/dev/null", O_WRONLY);
      dup2(null, 1);
      dup2(null, 2);
      for (int fd = 5; fd < 256; ++fd) close(fd);
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    close(in[0]);
    close(out[1]);
    to_browser_ = in[1];
    from_browser_ = out[0];
    return Call("Browser.getVersion", nlohmann::json::object()).status();
  }

  // Sends one command and returns its result; events in between are dropped.
  absl::StatusOr<nlohmann::json> Call(
      const std::string& method, const nlohmann::json& params, const std::string& session = "",
      std::chrono::milliseconds timeout = std::chrono::seconds(30)) {
    const int id = ++last_id_;
    nlohmann::json command = {{"id", id}, {"method", method}, {"params", params}};
    if (!session.empty()) command["sessionId"] = session;
    const std::string bytes = command.dump() + std::string(1, '\0');
    if (write(to_browser_, bytes.data(), bytes.size()) != static_cast<ssize_t>(bytes.size())) {
      return absl::UnavailableError(absl::StrCat(method, ": the browser's pipe is closed"));
    }
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      for (size_t end; (end = buffer_.find('\0')) != std::string::npos;) {
        const nlohmann::json message =
            nlohmann::json::parse(buffer_.substr(0, end), nullptr, false);
        buffer_.erase(0, end + 1);
        if (!message.is_object() || message.value("id", -1) != id) continue;
        if (message.contains("error")) {
          return absl::InternalError(absl::StrCat(method, ": ", message["error"].dump()));
        }
        return message.value("result", nlohmann::json::object());
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return absl::DeadlineExceededError(absl::StrCat(method, ": no reply"));
      pollfd p = {from_browser_, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
      char chunk[65536];
      const ssize_t n = read(from_browser_, chunk, sizeof(chunk));
      if (n <= 0) return absl::UnavailableError(absl::StrCat(method, ": the browser exited"));
      buffer_.append(chunk, n);
    }
  }

 private:
  pid_t pid_ = -1;
  std::string profile_;  // removed when the browser is gone
  int to_browser_ = -1, from_browser_ = -1;
  int last_id_ = 0;
  std::string buffer_;
};

// One page of the viewer in its own tab, 1280 x 800.
struct PageRun {
  std::string title;     // "negrasp viewer: ok" or "negrasp viewer: error" when finished
  nlohmann::json state;  // the page's scene-state
  std::string png;       // a screenshot, when asked for
  // After each of the `actions` given to OpenViewer, once the page has drawn a new frame: its
  // scene-state and (with screenshots) a screenshot.
  std::vector<nlohmann::json> after_states;
  std::vector<std::string> after_pngs;
};

// Evaluates `expression` in the page; a promise is awaited.
absl::StatusOr<std::string> Evaluate(Chromium& browser, const std::string& session,
                                     const std::string& expression) {
  absl::StatusOr<nlohmann::json> r = browser.Call(
      "Runtime.evaluate",
      {{"expression", expression}, {"returnByValue", true}, {"awaitPromise", true}}, session);
  if (!r.ok()) return r.status();
  const nlohmann::json& value = (*r)["result"]["value"];
  return value.is_string() ? value.get<std::string>() : std::string();
}

absl::StatusOr<std::string> Screenshot(Chromium& browser, const std::string& session) {
  absl::StatusOr<nlohmann::json> shot =
      browser.Call("Page.captureScreenshot", {{"format", "png"}}, session);
  if (!shot.ok()) return shot.status();
  std::string png;
  if (!absl::Base64Unescape(shot->value("data", ""), &png)) {
    return absl::InternalError("the screenshot is not base64");
  }
  return png;
}

// Opens `url`, waits (at most 45 s) for the page to say it finished, reads its state; then runs
// each of `actions` (JavaScript statements, e.g. moving a slider) and reads the state again once
// two more frames have been drawn.
absl::StatusOr<PageRun> OpenViewer(Chromium& browser, const std::string& url, bool screenshot,
                                   const std::vector<std::string>& actions = {}) {
  absl::StatusOr<nlohmann::json> target =
      browser.Call("Target.createTarget", {{"url", "about:blank"}});
  if (!target.ok()) return target.status();
  const std::string target_id = (*target)["targetId"];
  absl::StatusOr<nlohmann::json> attached =
      browser.Call("Target.attachToTarget", {{"targetId", target_id}, {"flatten", true}});
  if (!attached.ok()) return attached.status();
  const std::string session = (*attached)["sessionId"];
  for (const auto& [method, params] : std::vector<std::pair<std::string, nlohmann::json>>{
           {"Emulation.setDeviceMetricsOverride",
            {{"width", 1280}, {"height", 800}, {"deviceScaleFactor", 1}, {"mobile", false}}},
           {"Page.navigate", {{"url", url}}}}) {
    if (auto r = browser.Call(method, params, session); !r.ok()) return r.status();
  }
  PageRun run;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(45);
  while (!absl::StartsWith(run.title, "negrasp viewer: ok") &&
         !absl::StartsWith(run.title, "negrasp viewer: error")) {
    if (std::chrono::steady_clock::now() > deadline) {
      const absl::StatusOr<std::string> status =
          Evaluate(browser, session,
                   "document.getElementById('status').textContent + ' | ' + "
                   "document.getElementById('scene-state').textContent + ' | ' + "
                   "JSON.stringify(performance.getEntriesByType('resource').map("
                   "(e) => [e.name, e.decodedBodySize, Math.round(e.duration)]))");
      return absl::DeadlineExceededError(
          absl::StrCat("the page did not finish: title '", run.title, "', status '",
                       status.ok() ? *status : std::string(status.status().message()), "'"));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    absl::StatusOr<std::string> title = Evaluate(browser, session, "document.title");
    if (!title.ok()) return title.status();
    run.title = *title;
  }
  absl::StatusOr<std::string> text =
      Evaluate(browser, session, "document.getElementById('scene-state').textContent");
  if (!text.ok()) return text.status();
  run.state = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
  if (screenshot) {
    absl::StatusOr<std::string> png = Screenshot(browser, session);
    if (!png.ok()) return png.status();
    run.png = *std::move(png);
  }
  for (const std::string& action : actions) {
    absl::StatusOr<std::string> after = Evaluate(
        browser, session,
        absl::StrCat("(async () => { ", action,
                     "; for (let i = 0; i < 2; ++i) await new Promise(requestAnimationFrame);"
                     " return document.getElementById('scene-state').textContent; })()"));
    if (!after.ok()) return after.status();
    run.after_states.push_back(nlohmann::json::parse(*after, nullptr, false));
    if (screenshot) {
      absl::StatusOr<std::string> png = Screenshot(browser, session);
      if (!png.ok()) return png.status();
      run.after_pngs.push_back(*std::move(png));
    }
  }
  (void)browser.Call("Target.closeTarget", {{"targetId", target_id}});
  return run;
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
    chromium_found_ = stat(ChromiumPath().c_str(), &info) == 0;
    if (!chromium_found_) return;
    cluster_ = new testing::LocalCluster;
    start_ = cluster_->Start();
    browser_ = new Chromium;
    browser_start_ = browser_->Start();
  }
  static void TearDownTestSuite() {
    delete browser_;
    browser_ = nullptr;
    delete cluster_;
    cluster_ = nullptr;
  }
  void SetUp() override {
    ASSERT_TRUE(chromium_found_) << ChromiumPath() << " not found: install Debian's chromium "
                                 << "(scripts/install-deps.sh) or set NEGRASP_CHROMIUM";
    ASSERT_TRUE(start_.ok()) << start_;
    ASSERT_TRUE(browser_start_.ok()) << browser_start_;
  }
  // The finished page, or a failure naming why it did not finish.
  static PageRun Open(const std::string& url, bool screenshot = false,
                      const std::vector<std::string>& actions = {}) {
    absl::StatusOr<PageRun> run = OpenViewer(*browser_, url, screenshot, actions);
    EXPECT_TRUE(run.ok()) << run.status();
    return run.ok() ? *std::move(run) : PageRun{};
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
  static inline Chromium* browser_ = nullptr;
  static inline absl::Status browser_start_;
};

// Counts the pixels of F's red (lit, so a range) and of the chosen hand's tan in the 3-D view
// (right of the panel) of a PNG.
void CountColours(const std::string& png, int* width, int* height, int* red, int* tan) {
  int channels = 0;
  unsigned char* rgb =
      stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()),
                            static_cast<int>(png.size()), width, height, &channels, 3);
  *red = *tan = 0;
  if (rgb == nullptr) return;
  for (int y = 0; y < *height; ++y) {
    for (int x = 340; x < *width; ++x) {
      const unsigned char* p = rgb + 3 * (y * *width + x);
      if (p[0] > 150 && p[1] < 110 && p[2] < 110) ++*red;
      if (p[0] > 150 && p[1] > 100 && p[1] < p[0] - 25 && p[2] < p[1] - 15) ++*tan;
    }
  }
  stbi_image_free(rgb);
}

// Pixels of the 3-D view (right of the panel) that differ between two screenshots.
int ChangedPixels(const std::string& png_a, const std::string& png_b) {
  int w[2], h[2], channels = 0;
  unsigned char* rgb[2];
  const std::string* pngs[2] = {&png_a, &png_b};
  for (int i = 0; i < 2; ++i) {
    rgb[i] = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(pngs[i]->data()),
                                   static_cast<int>(pngs[i]->size()), &w[i], &h[i], &channels, 3);
  }
  int changed = -1;
  if (rgb[0] != nullptr && rgb[1] != nullptr && w[0] == w[1] && h[0] == h[1]) {
    changed = 0;
    for (int y = 0; y < h[0]; ++y) {
      for (int x = 340; x < w[0]; ++x) {
        const int at = 3 * (y * w[0] + x);
        changed += std::memcmp(rgb[0] + at, rgb[1] + at, 3) != 0;
      }
    }
  }
  for (unsigned char* p : rgb) stbi_image_free(p);
  return changed;
}

// What the page does after the grasp: the look-ahead slider to its first and last step, the
// point colouring to confidence and back.
const std::vector<std::string>& ViewerActions() {
  static const std::vector<std::string> actions = {
      "const s = document.getElementById('lookahead-step'); s.value = '0';"
      " s.dispatchEvent(new Event('input'))",
      "const s = document.getElementById('lookahead-step'); s.value = s.max;"
      " s.dispatchEvent(new Event('input'))",
      "const r = document.getElementById('colour-confidence'); r.checked = true;"
      " r.dispatchEvent(new Event('change'))",
      "const r = document.getElementById('colour-part'); r.checked = true;"
      " r.dispatchEvent(new Event('change'))",
  };
  return actions;
}

double Distance3(const nlohmann::json& a, const nlohmann::json& b) {
  if (!a.is_array() || !b.is_array() || a.size() != 3 || b.size() != 3) return -1;
  double sum = 0;
  for (int k = 0; k < 3; ++k) sum += std::pow(a[k].get<double>() - b[k].get<double>(), 2);
  return std::sqrt(sum);
}

TEST_F(ViewerTest, SceneHoldsObjectForbiddenPartHandAndParticles) {
  const PageRun run = Open(MugUrl(), /*screenshot=*/true, ViewerActions());
  EXPECT_EQ(run.title, "negrasp viewer: ok");
  const nlohmann::json& state = run.state;
  ASSERT_TRUE(state.is_object()) << run.title;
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

  // What the screen shows: F's red and the hand.
  const char* env = std::getenv("NEGRASP_VIEWER_SCREENSHOT");
  const std::string path = env != nullptr && *env
                               ? std::string(env)
                               : absl::StrCat(::testing::TempDir(), "/negrasp-viewer.png");
  std::ofstream(path, std::ios::binary) << run.png;
  int width = 0, height = 0, red = 0, tan = 0;
  CountColours(run.png, &width, &height, &red, &tan);
  EXPECT_EQ(width, 1280);
  EXPECT_EQ(height, 800);
  EXPECT_GT(red, 2000) << "F is not drawn red in " << path;
  EXPECT_GT(tan, 2000) << "the chosen hand is not drawn in " << path;
  std::printf("screenshot: %s (%d red and %d hand pixels)\n", path.c_str(), red, tan);

  // The look-ahead (S = 10 steps recorded): the last step is shown after the grasp; the slider
  // shows step 0 instead, and its markers are elsewhere and drawn elsewhere.
  ASSERT_EQ(run.after_states.size(), ViewerActions().size());
  ASSERT_EQ(run.after_pngs.size(), ViewerActions().size());
  const nlohmann::json& lookahead = state["lookahead"];
  EXPECT_EQ(lookahead.value("steps", 0), 10) << lookahead.dump();
  EXPECT_EQ(lookahead.value("step", -1), 9);
  EXPECT_EQ(lookahead["shown"], nlohmann::json({"lookahead/step 9"})) << lookahead.dump();
  const nlohmann::json& first = run.after_states[0]["lookahead"];
  const nlohmann::json& last = run.after_states[1]["lookahead"];
  EXPECT_EQ(first.value("step", -1), 0) << first.dump();
  EXPECT_EQ(first["shown"], nlohmann::json({"lookahead/step 0"})) << first.dump();
  EXPECT_EQ(last["shown"], nlohmann::json({"lookahead/step 9"})) << last.dump();
  EXPECT_EQ(last["centre"], lookahead["centre"]) << "back at the last step, back in place";
  EXPECT_GT(Distance3(first["centre"], last["centre"]), 0.002)
      << first.dump() << " vs " << last.dump();
  EXPECT_GT(run.after_states[0].value("frames", 0), state.value("frames", 0)) << "not redrawn";
  // Each final particle's path through its ancestry is drawn up to the step shown.
  EXPECT_EQ(lookahead.value("paths", 0), 8);
  EXPECT_EQ(lookahead.value("pathVertices", 0), 8 * 10);
  EXPECT_EQ(first.value("pathVertices", 0), 8 * 1);
  EXPECT_EQ(last.value("pathVertices", 0), 8 * 10);
  EXPECT_GT(ChangedPixels(run.after_pngs[0], run.after_pngs[1]), 50)
      << "steps 0 and 9 look the same on screen: " << run.after_states[0].dump();

  // The object's points with the grounding: F's points exactly red by part; by confidence the
  // colours change (on screen too), and by part again they are what they were.
  const nlohmann::json& by_part = state["points"];
  const nlohmann::json& by_confidence = run.after_states[2]["points"];
  const nlohmann::json& back = run.after_states[3]["points"];
  EXPECT_GT(by_part.value("count", 0), 100) << by_part.dump();
  EXPECT_TRUE(by_part.value("visible", false));
  EXPECT_EQ(by_part.value("mode", ""), "part");
  EXPECT_EQ(by_part.value("red", -1), state.value("forbiddenPoints", -2)) << by_part.dump();
  EXPECT_GE(by_part.value("distinct", 0), 2) << "F and the body in one colour";
  EXPECT_EQ(by_confidence.value("mode", ""), "confidence");
  EXPECT_NE(by_confidence.value("sum", 0.0), by_part.value("sum", 0.0)) << by_confidence.dump();
  EXPECT_GT(ChangedPixels(run.after_pngs[1], run.after_pngs[2]), 50)
      << "the confidence colours are not drawn";
  EXPECT_EQ(back.value("sum", 0.0), by_part.value("sum", 0.0));
  EXPECT_EQ(back.value("red", -1), by_part.value("red", -2));
}

// The check above can fail: a grasp the gateway refuses leaves no object and no hand, and the
// page says why.
TEST_F(ViewerTest, RefusedGraspShowsTheErrorAndNoHand) {
  const PageRun run =
      Open(Url("object=spaceship&instruction=Grasp%20the%20spaceship&n=4&s=4&run=1"));
  EXPECT_EQ(run.title, "negrasp viewer: error");
  const nlohmann::json& state = run.state;
  ASSERT_TRUE(state.is_object()) << run.title;
  EXPECT_EQ(state.value("status", ""), "error");
  EXPECT_THAT(state.value("error", ""), HasSubstr("INVALID_ARGUMENT"));
  EXPECT_THAT(state.value("error", ""), HasSubstr("'spaceship' is not a built-in"));
  EXPECT_EQ(state.value("hand", -1), 0);
  EXPECT_EQ(state.value("object", -1), 0);
}

// RFC 3986 percent-encoding of everything but unreserved characters.
std::string PercentEncode(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      absl::StrAppend(&out, "%", absl::Hex(c, absl::kZeroPad2));
    }
  }
  return out;
}

// An uploaded mesh file (a data: URL through ?mesh_url, as the file input reads a file): parsed
// by three.js in the page, sent as the request's mesh, grasped and drawn in one colour.
void ExpectUploadGrasped(const PageRun& run, const std::string& file) {
  const nlohmann::json& state = run.state;
  ASSERT_TRUE(state.is_object()) << file << ": " << run.title;
  ASSERT_EQ(state.value("status", ""), "ok") << file << ": " << state.dump();
  const nlohmann::json* object = Mesh(state, "object");
  ASSERT_NE(object, nullptr) << file << ": " << state.dump();
  EXPECT_EQ(object->value("triangles", 0), 12) << file << ": a box";
  EXPECT_TRUE(object->value("inScene", false)) << file;
  EXPECT_EQ(state.value("forbidden", -1), 0) << file;
  EXPECT_EQ(state.value("hand", 0), 1) << file;
  EXPECT_EQ(state.value("particles", 0), 4) << file;
}

std::string UploadQuery(const std::string& file_name, const std::string& contents) {
  return absl::StrCat("mesh_url=", PercentEncode("data:text/plain," + PercentEncode(contents)),
                      "&mesh_name=", file_name,
                      "&category=mug&instruction=Grasp%20the%20mug&n=4&s=4&validate=0&run=1");
}

TEST_F(ViewerTest, UploadedObjAndPlyAreGraspedAndDrawn) {
  const std::string corners =
      "-0.03 -0.03 0\n0.03 -0.03 0\n0.03 0.03 0\n-0.03 0.03 0\n"
      "-0.03 -0.03 0.06\n0.03 -0.03 0.06\n0.03 0.03 0.06\n-0.03 0.03 0.06\n";
  std::string obj = "# a 6 cm box, quads\n";
  for (const absl::string_view line : absl::StrSplit(corners, '\n', absl::SkipEmpty())) {
    absl::StrAppend(&obj, "v ", line, "\n");
  }
  absl::StrAppend(&obj, "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  ExpectUploadGrasped(Open(Url(UploadQuery("box.obj", obj))), "box.obj");
  const std::string ply = absl::StrCat(
      "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
      "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n",
      corners, "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n");
  ExpectUploadGrasped(Open(Url(UploadQuery("box.ply", ply))), "box.ply");
}

}  // namespace
}  // namespace negrasp
