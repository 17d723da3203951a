<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="DenseCorrDenseCorrespondence" class="vtkDCDenseCorrespondence" label="DC Dense Correspondence">
      <Documentation short_help="The whole densecorr job: the dense correspondence of two meshes."
                     long_help="Cuts both meshes along the closed paths of a landmark file, flattens every part with ABF++, aligns the flattenings and reads the map off them, both ways.">
        Runs every stage of densecorr on a source and a target mesh with the landmarks and closed
        paths of a landmark file: the path cutter on both, the ABF++ flattener on both, the
        boundary transfer, the cage deformer and the correspondence extractor. The first output is
        the source mesh with the point arrays TargetCellId, TargetBarycentric and TargetPoint (its
        image on the target); the second is the target with SourceCellId, SourceBarycentric and
        SourcePoint. Use the single filters instead to look at the intermediate results.
      </Documentation>
      <InputProperty name="Source" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The source mesh.</Documentation>
      </InputProperty>
      <InputProperty name="Target" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The target mesh.</Documentation>
      </InputProperty>
      <StringVectorProperty name="LandmarkFileName" command="SetLandmarkFileName" number_of_elements="1">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="json" file_description="densecorr landmark files"/>
        </Hints>
        <Documentation>The *.landmarks.json file with the landmarks and closed paths of the pair.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="GeodesicMethod" command="SetGeodesicMethod" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Edge Dijkstra"/>
          <Entry value="1" text="Smooth"/>
        </EnumerationDomain>
        <Documentation>How the cuts join consecutive landmarks: smooth geodesics (the default) or paths along edges.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxIterations" command="SetMaxIterations" number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Newton iterations of ABF++ at most, per part.</Documentation>
      </IntVectorProperty>
      <OutputPort name="source_to_target" index="0"/>
      <OutputPort name="target_to_source" index="1"/>
      <Hints>
        <ShowInMenu category="Dense Correspondence"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
