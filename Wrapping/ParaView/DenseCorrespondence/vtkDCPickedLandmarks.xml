<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="DenseCorrPickedLandmarks" class="vtkDCPickedLandmarks" label="DC Picked Landmarks">
      <Documentation short_help="Names points of a mesh, picked in the view, as its landmarks."
                     long_help="Landmarks from points of the input: those listed in Point Ids, in order, or every input point (e.g. of Extract Selection), named by Landmark Names, with closed and open paths through them.">
        Place landmarks in the GUI: select a point of the mesh (Select Points On, or Interactive
        Select Points On) and run the macro "DC Add Landmark" (shipped with the plugin), which
        adds the selected point to this filter's Point Ids, creating the filter on the mesh the
        first time; or fill Point Ids by hand. With no Point Ids, every point of the input is a
        landmark, in order (apply it to the output of Extract Selection). Landmark k is called
        the k-th of Landmark Names, or L(k+1) beyond them, so that two meshes picked in the same
        order pair up unnamed. Each entry of Closed Paths names the landmarks of one closed path,
        in order, separated by spaces or commas; each entry of Open Paths the landmarks of one
        open path (a slit), from where it starts, on a closed path or on an earlier open path, to
        its tip, alike; paths given on one mesh only serve both. Connect
        the output to the landmark inputs of DC Path Cutter, DC Dense Correspondence or DC
        Isopoint Evaluator, and save it with File > Save Data as 3D Slicer markups (.mrk.json).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>The mesh whose points are picked, or the picked points themselves.</Documentation>
      </InputProperty>
      <IntVectorProperty name="PointIds" command="AddPointId" clean_command="ClearPointIds" repeat_command="1" number_of_elements_per_command="1" number_of_elements="0">
        <Documentation>The input's points that are landmarks, in landmark order (empty: every point).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="LandmarkNames" command="AddLandmarkName" clean_command="ClearLandmarkNames" repeat_command="1" number_of_elements_per_command="1" number_of_elements="0">
        <Documentation>The landmarks' names, in landmark order; landmarks beyond them are called L1, L2, ... by position.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ClosedPaths" command="AddClosedPath" clean_command="ClearClosedPaths" repeat_command="1" number_of_elements_per_command="1" number_of_elements="0">
        <Documentation>The closed paths, each the names of its landmarks in order, separated by spaces or commas (at least 3).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="OpenPaths" command="AddOpenPath" clean_command="ClearOpenPaths" repeat_command="1" number_of_elements_per_command="1" number_of_elements="0">
        <Documentation>The open paths (slits), in order, each the names of its landmarks separated by spaces or commas (at least 2): from where it starts, a landmark on a closed path or on an earlier open path, to its tip. No other of its landmarks is on any other path. The cut opens the mesh along it without dividing the part, whose boundary then runs up one side of the slit and back down the other.</Documentation>
      </StringVectorProperty>
      <PropertyGroup label="Landmarks">
        <Property name="PointIds"/>
        <Property name="LandmarkNames"/>
      </PropertyGroup>
      <PropertyGroup label="Paths">
        <Property name="ClosedPaths"/>
        <Property name="OpenPaths"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Dense Correspondence"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
