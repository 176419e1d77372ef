# The one negation vocabulary (issue 17): read by the writer below and by services/parser.
negrasp_library(NAME negrasp_negation_vocabulary SOURCES negation_vocabulary.cc DEPS absl::strings)
negrasp_test(NAME negation_vocabulary_test SOURCES negation_vocabulary_test.cc
  DEPS negrasp_negation_vocabulary)
negrasp_library(NAME negrasp_instructions
  SOURCES instructions.cc family_writer.cc neggrasp.cc internal/writing.cc
  DEPS negrasp_hand_layout negrasp_ontology negrasp_negation_vocabulary negrasp_text)
negrasp_test(NAME instructions_test SOURCES instructions_test.cc DEPS negrasp_instructions)
