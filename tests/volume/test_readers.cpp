#include <gtest/gtest.h>

#include "photic/volume/volume.h"

TEST(VolumeReaders, Placeholder) {}
