negrasp_library(NAME negrasp_ontology SOURCES ontology.cc)
negrasp_test(NAME ontology_test SOURCES ontology_test.cc DEPS negrasp_ontology)
