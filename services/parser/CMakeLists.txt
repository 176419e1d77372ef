# Instruction parser (paper Sec. 3.2, Appendix "LLM Instruction Parser").
# Snowball stemmer (Debian libstemmer-dev) for part names in either number.
find_path(STEMMER_INCLUDE_DIR libstemmer.h REQUIRED)
find_library(STEMMER_LIBRARY stemmer REQUIRED)
negrasp_library(NAME negrasp_parser
  SOURCES input_validation.cc negation_cues.cc stemmer.cc rule_parser.cc rules/tokenizer.cc
          rules/word_classes.cc rules/lexicon.cc rules/cues.cc rules/analysis.cc rules/scope.cc
          rules/cue_processing.cc rules/rewrite.cc prompts.cc reply_validator.cc
          circuit_breaker.cc chat_client.cc parser_metrics.cc llm_parser.cc
          instruction_parser.cc
  DEPS negrasp_status negrasp_ontology negrasp_text absl::strings
       absl::status absl::statusor
       absl::synchronization absl::time CURL::libcurl nlohmann_json::nlohmann_json
       prometheus-cpp::core ${STEMMER_LIBRARY})

# The rule parser's parts (rules/): tokenizer, word classes and lexicon, cues, analysis and rewrite.
negrasp_test(NAME parser_rules_test
  SOURCES rules/tokenizer_test.cc rules/lexicon_test.cc rules/cues_test.cc rules/analysis_test.cc
  DEPS negrasp_parser)
negrasp_test(NAME parser_rule_test SOURCES rule_parser_test.cc
  DEPS negrasp_parser negrasp_instructions negrasp_testing absl::strings)
# The held-out negation table (testdata/heldout_negations.tsv): scored here, read by no rule code.
negrasp_test(NAME parser_heldout_test SOURCES rule_parser_heldout_test.cc
  DEPS negrasp_parser negrasp_ontology negrasp_testing absl::strings)

# Test-only: a real HTTP/1.1 server on loopback with scripted replies.
negrasp_library(NAME negrasp_parser_test_http SOURCES scripted_http_server.cc
  DEPS negrasp_status absl::strings absl::statusor absl::synchronization absl::time
       nlohmann_json::nlohmann_json Threads::Threads)
negrasp_test(NAME parser_llm_test SOURCES llm_parser_test.cc TIMEOUT 120
  DEPS negrasp_parser negrasp_parser_test_http)

# The gRPC edge and the binary.
negrasp_library(NAME negrasp_parser_service SOURCES parser_service.cc
  DEPS negrasp_parser negrasp_rpc_server negrasp_proto gRPC::grpc++)
negrasp_executable(NAME negrasp-parser SOURCES main.cc
  DEPS negrasp_parser_service absl::flags absl::flags_parse)
negrasp_test(NAME parser_service_test SOURCES parser_service_test.cc TIMEOUT 120
  LABELS integration
  DEPS negrasp_parser_service negrasp_parser_test_http negrasp_testing negrasp_proto)
add_dependencies(parser_service_test negrasp-parser)
negrasp_test(NAME parser_unit_test SOURCES parser_unit_test.cc DEPS negrasp_parser)
negrasp_benchmark(NAME parser_bench SOURCES parser_bench.cc
  DEPS negrasp_parser negrasp_parser_test_http)
negrasp_test(NAME parser_stemmer_test SOURCES stemmer_test.cc DEPS negrasp_parser)
# The parser on both NegGrasp instruction writers (template and held-out families, issue 16).
negrasp_test(NAME parser_writer_families_test SOURCES parser_writer_families_test.cc
  DEPS negrasp_parser negrasp_instructions negrasp_ontology)
