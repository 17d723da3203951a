densecorr_add_gtest(TestCoreCommon SOURCES
  TestHalfedgeTopology.cxx
  TestOFFReader.cxx)
