<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="DenseCorrCageDeformer" class="vtkDCCageDeformer" label="DC Cage Deformer">
      <Documentation short_help="Moves each flattened source part so its interior landmarks meet the target's."
                     long_help="Stage 4 of densecorr: a fold-over-free cage through the boundary and the interior landmarks carries the source's interior landmarks onto the target's.">
        Stage 4 of densecorr. Takes the source and target with aligned boundaries (from the DC
        Boundary Transfer). In each pair of parts, the landmarks inside both parts are moved from
        their source to their target positions by a cage: a constrained Delaunay triangulation of
        the source part's boundary polygon and its interior landmarks, moved in steps that never
        fold a cage or part triangle, with the boundary fixed. A part triangle that lies across
        cage edges and would fold is split along them (the pieces replace it, the points added
        are appended with their location on the input mesh), so that each piece moves affinely.
        Parts without interior landmarks pass through. Field arrays report per source part the
        cage size (vertices, triangles, Steiner vertices), the triangles split and points added,
        the steps, landmark residuals before and after, and folded triangles.
      </Documentation>
      <InputProperty name="Source" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The source with its boundaries aligned.</Documentation>
      </InputProperty>
      <InputProperty name="Target" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The target with its boundaries aligned.</Documentation>
      </InputProperty>
      <IntVectorProperty name="MaximumSteps" command="SetMaximumSteps" number_of_elements="1" default_values="2000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000000"/>
        <Documentation>
          Most steps the landmarks of one part may take before the deformer gives up and reports
          what it could not do.
        </Documentation>
      </IntVectorProperty>
      <OutputPort name="Source" index="0"/>
      <OutputPort name="Target" index="1"/>
      <Hints>
        <ShowInMenu category="Dense Correspondence"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
