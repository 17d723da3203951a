<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="DenseCorrMapRefiner" class="vtkDCMapRefiner" label="DC Map Refiner">
      <Documentation short_help="Lowers the isometric distortion of each aligned source part's map, without folds."
                     long_help="Stage 4b of densecorr: moves the source parts' interior vertices over the target's flattenings to lower the symmetric Dirichlet energy of the map, boundaries and landmarks fixed, never inverting a triangle.">
        Stage 4b of densecorr, between the DC Cage Deformer and the DC Correspondence Extractor.
        Takes the aligned source and target. In each pair of parts, the source part's interior
        vertices move over the target part's flattening to lower the symmetric Dirichlet energy
        of the map from the source surface to the target surface (Newton steps with projected
        Hessians, each cut short of the first planar triangle it would invert), so the map stays
        bijective; the boundary vertices and the landmarks stay where the alignment put them, so
        the map stays continuous across the cuts and exact at the landmarks. Parts that arrive
        folded pass through, with a warning. The source gets cell arrays MapEnergy,
        MapLogAreaScale and MapConformalDistortion (the map's distortion per triangle, to colour
        by) and field arrays per part (PartRefined, PartRefinementIterations,
        PartRefinementSeconds) and of the distortion before and after, per part and overall.
      </Documentation>
      <InputProperty name="Source" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The aligned source (the cage deformer's first output).</Documentation>
      </InputProperty>
      <InputProperty name="Target" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The aligned target (the cage deformer's second output).</Documentation>
      </InputProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>
          Most Newton steps per part.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RelativeDecrease" command="SetRelativeDecrease" number_of_elements="1" default_values="0.01" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          A part stops once a Newton step lowers its energy by less than this fraction of what it
          has above an isometry's (4 per unit area): a fraction of the distortion left.
        </Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Source" index="0"/>
      <OutputPort name="Target" index="1"/>
      <Hints>
        <ShowInMenu category="Dense Correspondence"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
