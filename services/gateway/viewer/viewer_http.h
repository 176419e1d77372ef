#pragma once
// The browser viewer on the gateway's HTTP port (the port of /metrics and POST /v1/grasp):
//
//   GET  /viewer               the page (web/src/index.html)
//   GET  /viewer/viewer.js     its script: three.js and web/src/viewer.js, bundled by esbuild
//                              into web/dist/viewer.js (committed; web/build.sh rebuilds it)
//   GET  /viewer/objects.json  the built-in objects the page offers, ["mug", ...]
//   POST /v1/scene             {"request": GraspRequest, "response": GraspResponse,
//                              "particles": bool} in proto3 JSON -> the grasp's scene as glTF
//                              binary (model/gltf-binary), what `negrasp-cli grasp --scene` writes
//
//   rpc::ServiceHost host(options);
//   gateway::AddViewerRoutes(&host);
//
// The page and its script are compiled into the binary, so nothing is fetched at run time and
// the viewer works wherever the gateway runs. The page calls POST /v1/grasp, then POST /v1/scene
// with the request and the response, so the hand mesh and part colours come from the same C++
// code as the CLI's scene files (clients/cli/grasp_scene.h) and the page has no kinematics.
// POST /v1/scene calls no service: it draws what the caller sends (at most kMaxSceneParticles
// hands), so it needs no token. Errors are google.rpc.Status JSON, as on POST /v1/grasp.

#include <string_view>

#include "common/rpc/metrics_http.h"
#include "common/rpc/server.h"

namespace negrasp::gateway {

// More particles than a GraspRequest may ask for (256) are refused, naming the count.
inline constexpr int kMaxSceneParticles = 256;

// The embedded assets, for tests.
std::string_view ViewerPage();
std::string_view ViewerScript();

// The handler of POST /v1/scene.
rpc::HttpResponse AnswerScene(const rpc::HttpRequest& http);

// REQUIRES: before host->Start().
void AddViewerRoutes(rpc::ServiceHost* host);

}  // namespace negrasp::gateway
