<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="DenseCorrLandmarkWriter" class="vtkDCLandmarkWriter" label="densecorr landmarks">
      <Documentation short_help="Writes a mesh's landmarks as 3D Slicer markups or CSV.">
        Writes the landmarks of DC Landmark Reader or DC Picked Landmarks as a file of one mesh's
        landmarks: 3D Slicer markups (.mrk.json: the points on no path as a point list, each
        closed path a closed curve, each open path an open curve, in LPS) or CSV (name,x,y,z;
        no paths). densecorr
        map --source-landmarks/--target-landmarks reads them, and densecorr landmarks convert
        makes a pair of them one densecorr landmark file. The file appears whole or not at all.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The landmarks (points with a LandmarkName point array).</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" panel_visibility="never">
        <Documentation>The file to write: .mrk.json or .csv.</Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="json" file_description="densecorr landmarks as 3D Slicer markups (.mrk.json)"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
