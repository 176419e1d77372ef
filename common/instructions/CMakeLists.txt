negrasp_library(NAME negrasp_instructions
  SOURCES instructions.cc family_writer.cc neggrasp.cc internal/writing.cc
  DEPS negrasp_hand_layout negrasp_ontology negrasp_text)
negrasp_test(NAME instructions_test SOURCES instructions_test.cc DEPS negrasp_instructions)
