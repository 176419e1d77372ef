# The browser viewer at /viewer on the gateway's HTTP port. The page (web/src/index.html) and the
# committed bundle (web/dist/viewer.js: three.js + web/src/*.js by esbuild, rebuilt with
# web/build.sh) are compiled into the gateway as byte arrays, so the build needs neither node
# nor the network.
set(_viewer_assets)
foreach(_asset "web/src/index.html;kViewerPage" "web/dist/viewer.js;kViewerScript")
  list(GET _asset 0 _file)
  list(GET _asset 1 _symbol)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/${_symbol}.cc)
  add_custom_command(OUTPUT ${_out}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/${_file} -DOUTPUT=${_out}
            -DSYMBOL=${_symbol} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${_file} ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
    COMMENT "Embedding ${_file}")
  list(APPEND _viewer_assets ${_out})
endforeach()

negrasp_library(NAME negrasp_gateway_viewer SOURCES viewer_http.cc
  DEPS negrasp_rpc_server negrasp_proto negrasp_cli_lib negrasp_scene negrasp_ontology
       nlohmann_json::nlohmann_json absl::status absl::strings)
if(TARGET negrasp_gateway_viewer)
  target_sources(negrasp_gateway_viewer PRIVATE ${_viewer_assets})
endif()
negrasp_test(NAME viewer_http_test SOURCES viewer_http_test.cc
  DEPS negrasp_gateway_viewer negrasp_scene negrasp_testing)

# The committed bundle is built from the committed sources (a hash in its first line).
add_test(NAME viewer_bundle_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/web/build.sh --check)
set_tests_properties(viewer_bundle_test PROPERTIES LABELS unit TIMEOUT 30)
