target_sources(DenseCorrCore PRIVATE
  HalfedgeTopology.cxx
  OFFReader.cxx)
