<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="DenseCorrBoundaryTransfer" class="vtkDCBoundaryTransfer" label="DC Boundary Transfer">
      <Documentation short_help="Aligns the boundaries of each pair of flattened parts."
                     long_help="Stage 3 of densecorr: per pair of parts, the lower-distortion flattening gives the boundary; the other part's boundary is placed on it and its interior solved again.">
        Stage 3 of densecorr. Takes the flattened source and target (from the DC ABF Flattener)
        and pairs their parts by the landmarks they contain. For each pair, the flattening with the
        lower distortion (Sander L2 stretch, then Linf) is the reference; the other part's boundary
        is placed on the reference boundary (boundary landmarks on their partners, the vertices
        between two landmarks at the same fraction of 3-D arc length) and its interior solved
        again with that boundary pinned, keeping its own flattened shape. Folded triangles are
        repaired by local relaxation, and those that remain are untangled with the boundary pinned
        (PartTransferUntangled). A reference boundary that laps over itself (slit fingers that
        overlap in the plane) is opened into a simple polygon and both parts are solved anew inside
        it (PartTransferOpenedBoundary). Where folds remain (a part whose flattening shrinks a
        protrusion to nothing), or the reference's own flattening folds, both parts of the pair
        are mapped onto one disk instead, by convex combinations, which cannot fold there; a
        fold-free pair goes there only where the disk's map is clearly less distorted;
        PartTransferCommonDisk marks those pairs. What
        stays folded is counted in the field array PartTransferFlipped; PartGaveBoundary tells
        which side of each pair was the reference.
      </Documentation>
      <InputProperty name="Source" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The flattened source mesh.</Documentation>
      </InputProperty>
      <InputProperty name="Target" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The flattened target mesh.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Reference" command="SetReference" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Lower Distortion"/>
          <Entry value="1" text="Source"/>
          <Entry value="2" text="Target"/>
        </EnumerationDomain>
        <Documentation>
          Which flattening of each pair gives the boundary: the one with the lower distortion (the
          method's rule), or always the source's or the target's.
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
