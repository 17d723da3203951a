paraview_add_plugin(DenseCorrespondence
  VERSION "${PROJECT_VERSION}"
  MODULES ${densecorr_modules}
  SERVER_MANAGER_XML
    vtkDCMeshReader.xml
    vtkDCLandmarkReader.xml
    vtkDCPickedLandmarks.xml
    vtkDCLandmarkWriter.xml
    vtkDCPathCutter.xml
    vtkDCABFFlattener.xml
    vtkDCBoundaryTransfer.xml
    vtkDCCageDeformer.xml
    vtkDCMapRefiner.xml
    vtkDCCorrespondenceExtractor.xml
    vtkDCAttributeTransfer.xml
    vtkDCMorph.xml
    vtkDCDenseCorrespondence.xml
    vtkDCIsopointEvaluator.xml)
