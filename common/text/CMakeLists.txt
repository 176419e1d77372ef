# Text plumbing: apostrophe folding, the word splitter, FNV-1a (text.h).
negrasp_library(NAME negrasp_text SOURCES text.cc)
negrasp_test(NAME text_test SOURCES text_test.cc DEPS negrasp_text)
