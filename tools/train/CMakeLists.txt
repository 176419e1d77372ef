# Flow-matching trainer of the grasp generator (paper Sec. 3.1).
negrasp_library(NAME negrasp_trainer
  SOURCES trainer.cc synthetic_dataset.cc
  DEPS negrasp_model negrasp_dataset negrasp_ontology negrasp_hand)
negrasp_executable(NAME negrasp-train
  SOURCES train_main.cc
  DEPS negrasp_trainer absl::flags absl::flags_parse)
negrasp_test(NAME trainer_test SOURCES trainer_test.cc DEPS negrasp_trainer TIMEOUT 120)
negrasp_benchmark(NAME train_bench SOURCES train_bench.cc DEPS negrasp_trainer)
negrasp_executable(NAME negrasp-eval-generator
  SOURCES eval_generator_main.cc
  DEPS negrasp_trainer negrasp_hand_object negrasp_geometry absl::flags absl::flags_parse)
