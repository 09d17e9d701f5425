#pragma once
// A classifier training short enough for a unit test (seconds, not
// minutes): the paper's hosm sets of Table 2, 45 excitation frequencies of
// 2 s, short records. Callers change what their test is about.
#include <string>

#include "optimize/classifier/classifier_training.hpp"

namespace raisc::test {

inline ClassifierTrainingConfig short_training(double train_duration = 20, double test_duration = 8,
                                               double validation_segment = 4) {
  ClassifierTrainingConfig t;
  t.base.controller.type = "hosm";
  t.gains = read_controller_database(std::string(RAISC_SOURCE_DIR) + "/studies/gains/paper_table2.yaml");
  t.train_duration = train_duration;
  t.test_duration = test_duration;
  t.validation_segment = validation_segment;
  t.excitation_frequencies = 45;
  t.excitation_duration = 2;
  return t;
}

}  // namespace raisc::test
