<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="DenseCorrABFFlattener" class="vtkDCABFFlattener" label="DC ABF Flattener">
      <Documentation short_help="Flattens every part of a segmented mesh with ABF++."
                     long_help="Stage 2 of densecorr: each part (PartId) is flattened on its own with ABF++ and free boundary, with Sander's stretch per face and per part.">
        Flattens each part of a segmented mesh (cell array PartId, as the path cutter makes it;
        a mesh without PartId is one part) with ABF++ (Sheffer et al. 2005), free boundary, and
        reconstructs planar positions from the angles by least squares. Parts must be
        topological disks. When ABF++ does not converge, or its result folds, the part is
        flattened by LSCM instead and the field array PartMethod and PartNote say so. The output
        keeps the points in order at their planar positions (z = 0), the 3-D positions in the
        point array Position3D, per-face stretch (StretchL2, StretchLinf) and Flipped flags, and
        per-part figures as field data.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A segmented mesh (from the path cutter) or a mesh that is a topological disk.</Documentation>
      </InputProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations" number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Newton iterations of ABF++ at most. Real parts converge in a handful; with 0 each part
          is the reconstruction of its initial angles or LSCM's flattening, whichever stretches
          less.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumAngle" command="SetMinimumAngle" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="60"/>
        <Documentation>
          Smallest optimal angle ABF++ aims at, in degrees: needle triangles would otherwise
          dominate its energy.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumAngle" command="SetMaximumAngle" number_of_elements="1" default_values="179" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="60" max="180"/>
        <Documentation>Largest optimal angle ABF++ aims at, in degrees.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Dense Correspondence"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
