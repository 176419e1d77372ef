# Text plumbing: apostrophe folding, the word splitter, FNV-1a (text.h), and the one negation
# vocabulary (negation_vocabulary.h) read by services/parser and common/instructions.
negrasp_library(NAME negrasp_text SOURCES text.cc negation_vocabulary.cc DEPS absl::strings)
negrasp_test(NAME text_test SOURCES text_test.cc DEPS negrasp_text)
negrasp_test(NAME negation_vocabulary_test SOURCES negation_vocabulary_test.cc DEPS negrasp_text)
