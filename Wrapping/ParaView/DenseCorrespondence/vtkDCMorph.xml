<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="DenseCorrMorph" class="vtkDCMorph" label="DC Morph">
      <Documentation short_help="One mesh of a map at the other mesh's shape, blended."
                     long_help="Moves each point of a mapped mesh towards its image on the other mesh: the registered template at Blend 1.">
        Takes a mapping file (source_to_target.vtp or target_to_source.vtp, or the DC Dense
        Correspondence's output) and moves each point to (1 - Blend) x + Blend image. At Blend 0
        it is the mesh itself, at 1 the mesh's connectivity laid onto the other surface. Animate
        Blend to watch one shape become the other.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A mapping file: a mesh with TargetPoint (or SourcePoint), as densecorr map writes it.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Blend" command="SetBlend" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>How far towards the other shape, from 0 (not at all) to 1 (all the way).</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Morph">
        <Property name="Blend"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Dense Correspondence"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
