<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="DenseCorrLandmarkReader" class="vtkDCLandmarkReader" label="DC Landmark Reader">
      <Documentation short_help="Reads a mesh's landmarks from a landmark file, placed on the mesh."
                     long_help="One mesh's landmarks from a densecorr landmark file, 3D Slicer markups (.mrk.json, .fcsv) or CSV, as points with a LandmarkName array and the closed and open paths in field data.">
        Apply it to the mesh the landmarks belong to. FileName is a densecorr landmark file
        (*.landmarks.json, of which Side chooses the source's or the target's locations) or a
        file of one mesh's landmarks: 3D Slicer markups (.mrk.json: point lists, closed
        curves as closed paths, and open curves as open paths), 3D Slicer's .fcsv, or CSV with
        a header name,x,y,z. Each
        landmark is placed on the mesh (a position snapped to the closest point of the
        surface). The output, a point per landmark with the point array LandmarkName and the
        closed paths as the field arrays ClosedPaths and ClosedPathsOffsets (the open paths as
        OpenPaths and OpenPathsOffsets), is what the
        landmark inputs of DC Path Cutter, DC Dense Correspondence and DC Isopoint Evaluator
        take, and what File > Save Data writes back as .mrk.json or CSV.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The mesh the landmarks lie on.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="json fcsv csv" file_description="landmark files (densecorr, 3D Slicer markups, CSV)"/>
        </Hints>
        <Documentation>The landmark file: *.landmarks.json, .mrk.json, .fcsv or .csv.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Side" command="SetSide" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Source"/>
          <Entry value="1" text="Target"/>
        </EnumerationDomain>
        <Documentation>Which side of a densecorr landmark file the mesh is (a file of one mesh's landmarks has one side).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Dense Correspondence"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
