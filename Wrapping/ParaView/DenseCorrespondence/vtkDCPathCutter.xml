<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="DenseCorrPathCutter" class="vtkDCPathCutter" label="DC Path Cutter">
      <Documentation short_help="Cuts a mesh along closed geodesic paths into disk-like parts."
                     long_help="Stage 1 of densecorr: landmarks become vertices, consecutive landmarks of each closed path are joined by geodesics, and the mesh is cut along them into parts.">
        Reads the landmarks and closed paths of a densecorr landmark file (*.landmarks.json) for
        one side of a source/target pair, makes every landmark a mesh vertex, joins consecutive
        landmarks of each closed path by a geodesic, splits the triangles the geodesics cross and
        cuts the mesh along them. The first output is the segmented mesh with the cell array
        PartId and the point arrays OriginalPointId, InputCellId, InputBarycentric, UncutPointId
        and LandmarkId; the second output holds the paths as polylines with their lengths.
        Every part must be a topological disk: holes are closed first (FillHoles), and connected
        components that hold no landmark are left out with a warning.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The triangle mesh to cut (polygons are fanned from their first corner).</Documentation>
      </InputProperty>
      <InputProperty name="Landmarks" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>This mesh's landmarks as data (DC Landmark Reader, DC Picked Landmarks), used in place of LandmarkFileName when connected.</Documentation>
      </InputProperty>
      <StringVectorProperty name="LandmarkFileName" command="SetLandmarkFileName" number_of_elements="1">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="json" file_description="densecorr landmark files"/>
        </Hints>
        <Documentation>The *.landmarks.json file with the landmarks and closed paths of the pair.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Side" command="SetSide" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Source"/>
          <Entry value="1" text="Target"/>
        </EnumerationDomain>
        <Documentation>Which side of the landmark file the input mesh is.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GeodesicMethod" command="SetGeodesicMethod" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Edge Dijkstra"/>
          <Entry value="1" text="Smooth"/>
        </EnumerationDomain>
        <Documentation>
          How consecutive landmarks are joined: Smooth geodesics that cross triangles (shortest
          paths on the surface, the default), or Edge Dijkstra shortest paths along mesh edges
          (faster, zig-zag).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AllowNonDiskParts" command="SetAllowNonDiskParts" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Keep parts that are not topological disks (with a warning) instead of failing. Such
          parts cannot be flattened without distortion along their extra boundaries or handles.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FillHoles" command="SetFillHoles" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Close the mesh's holes (boundary loops, as scans have) before cutting, so that the
          closed paths cut it into disks: every loop when the landmark file has closed paths, all
          but the longest when it has none (a disk keeps its rim). Each hole gets a refined,
          faired patch after the input's points and triangles; the correspondence extractor keeps
          the map off the patches. A warning names the holes filled.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Snap" command="SetSnap" number_of_elements="1" default_values="0.001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.3"/>
        <Documentation>
          Barycentric distance below which a landmark reuses a nearby vertex or lies on the
          nearby edge instead of splitting its triangle; keeps needle triangles out of the mesh.
        </Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Landmarks">
        <Property name="LandmarkFileName"/>
        <Property name="Side"/>
      </PropertyGroup>
      <PropertyGroup label="Cut">
        <Property name="GeodesicMethod"/>
        <Property name="FillHoles"/>
        <Property name="AllowNonDiskParts"/>
        <Property name="Snap"/>
      </PropertyGroup>
      <OutputPort name="Segmented Mesh" index="0"/>
      <OutputPort name="Paths" index="1"/>
      <Hints>
        <ShowInMenu category="Dense Correspondence"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
