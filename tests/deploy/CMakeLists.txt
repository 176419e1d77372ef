# deploy_config_test: checks Dockerfile, deploy/compose.yaml, deploy/k8s/, Prometheus and the
# Grafana dashboard against the built binaries (their --helpfull flags), deploy/local.conf's
# ports and the metric names in the sources. No Docker engine is needed.
set(_deploy_binaries negrasp-gateway negrasp-parser negrasp-grounding negrasp-sampler
    negrasp-physics negrasp-cli negrasp-eval)
set(_deploy_required)
set(_deploy_missing)
foreach(b ${_deploy_binaries})
  if(TARGET ${b})
    list(APPEND _deploy_required ${PROJECT_BINARY_DIR}/bin/${b})
  else()
    # Outside strict mode a service folder may not be written yet: the test then reads that
    # binary's flags from its sources and says so. In the finished tree every target exists.
    list(APPEND _deploy_missing ${b})
  endif()
endforeach()
if(_deploy_missing)
  message(STATUS "deploy_config_test: not built here, flags read from sources: ${_deploy_missing}")
endif()
string(REPLACE ";" "," _deploy_missing_csv "${_deploy_missing}")
add_test(NAME deploy_config_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/deploy_config_test.py
          --bin ${PROJECT_BINARY_DIR}/bin --root ${PROJECT_SOURCE_DIR}
          --allow_missing=${_deploy_missing_csv})
# CTest runs after the full build; a binary that failed to build is reported, not skipped.
set_tests_properties(deploy_config_test PROPERTIES LABELS unit TIMEOUT 120
  REQUIRED_FILES "${_deploy_required}")
