#pragma once
// A small in-memory dataset for tests and benchmarks of the trainer, built without the dataset
// generator: ellipsoids labelled as mugs (body = lower half, handle = upper half), `grasps` grasps
// per object with three contacts each, one positive instruction per grasp and one negated one
// (which the trainer must ignore). The last object is the test split, the rest train.
//
// Not a stand-in for data/small: the grasps are arbitrary vectors, not physically valid.

#include "common/dataset/dataset.h"

namespace negrasp::train {

dataset::Dataset MakeSyntheticDataset(int num_objects, int grasps_per_object,
                                      int points_per_object = 400);

}  // namespace negrasp::train
