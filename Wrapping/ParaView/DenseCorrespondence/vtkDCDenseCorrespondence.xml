<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="DenseCorrDenseCorrespondence" class="vtkDCDenseCorrespondence" label="DC Dense Correspondence">
      <Documentation short_help="The whole densecorr job: the dense correspondence of two meshes."
                     long_help="Cuts both meshes along the closed paths of a landmark file, flattens every part with ABF++, aligns the flattenings and reads the map off them, both ways.">
        Runs every stage of densecorr on a source and a target mesh with the landmarks and closed
        paths of a landmark file: the path cutter on both, the ABF++ flattener on both, the
        boundary transfer, the cage deformer, the map refiner (when Refine is on) and the
        correspondence extractor. The first output is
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
      <InputProperty name="SourceLandmarks" port_index="2" command="SetInputConnection">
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
        <Documentation>The source mesh's landmarks as data (DC Landmark Reader, DC Picked Landmarks), in place of LandmarkFileName; connect TargetLandmarks too. The two are paired by name; closed paths given on one mesh only serve both.</Documentation>
      </InputProperty>
      <InputProperty name="TargetLandmarks" port_index="3" command="SetInputConnection">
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
        <Documentation>The target mesh's landmarks as data, paired with SourceLandmarks by name.</Documentation>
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
        <Documentation>
          How the cuts join consecutive landmarks (the path cutter's GeodesicMethod): Smooth
          geodesics that cross triangles (the default), or Edge Dijkstra shortest paths along
          mesh edges (faster, zig-zag).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FillHoles" command="SetFillHoles" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Close both meshes' holes (boundary loops, as scans have) with refined, faired patches
          before cutting (the path cutter's FillHoles): every loop when the landmark file has
          closed paths, all but the longest when it has none. The map is kept off the patches.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AutomaticSlits" command="SetAutomaticSlits" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Cut open paths (slits) to the interior landmarks that the source's flattening shrinks to
          nothing, such as the tips of legs, tails, horns and fingers inside a part, so that their
          protrusions flatten as strips instead of folding. Decided once on the source, applied to
          both meshes, named in a warning and listed in the report's automatic_open_paths, which
          can be copied into the landmark file's open_paths.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AllowNonDiskParts" command="SetAllowNonDiskParts" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Keep parts that are not topological disks (with a warning) instead of failing (the path
          cutter's AllowNonDiskParts). Such parts cannot be flattened without distortion.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Snap" command="SetSnap" number_of_elements="1" default_values="0.001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.3"/>
        <Documentation>
          Barycentric distance below which a landmark reuses a nearby vertex or lies on the nearby
          edge instead of splitting its triangle (the path cutter's Snap).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Newton iterations of ABF++ at most, per part (the ABF flattener's MaximumIterations);
          with 0 each part is the reconstruction of its initial angles or LSCM's flattening,
          whichever stretches less.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumAngle" command="SetMinimumAngle" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="60"/>
        <Documentation>
          Smallest optimal angle ABF++ aims at, in degrees (the ABF flattener's MinimumAngle):
          needle triangles would otherwise dominate its energy.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumAngle" command="SetMaximumAngle" number_of_elements="1" default_values="179" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="60" max="180"/>
        <Documentation>Largest optimal angle ABF++ aims at, in degrees (the ABF flattener's MaximumAngle).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Reference" command="SetReference" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Lower Distortion"/>
          <Entry value="1" text="Source"/>
          <Entry value="2" text="Target"/>
        </EnumerationDomain>
        <Documentation>
          Which flattening of each pair of parts gives the boundary (the boundary transfer's
          Reference): the one with the lower distortion (the method's rule), or always the
          source's or the target's.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumSteps" command="SetMaximumSteps" number_of_elements="1" default_values="2000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000000"/>
        <Documentation>
          Most steps the landmarks of one part may take in the cage deformation (the cage
          deformer's MaximumSteps) before it gives up and reports what it could not do.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Refine" command="SetRefine" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          After the cage, lower each part's isometric distortion (the map refiner): the interior
          vertices move to lower the map's symmetric Dirichlet energy, never folding, boundaries
          and landmarks fixed. Off by default: on the benchmark suite's pairs it lowers the
          distortion but raises the ground-truth error of more pairs than it lowers.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RefinementMaximumIterations" command="SetRefinementMaximumIterations" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>
          Most Newton steps per part of the refinement (the map refiner's MaximumIterations).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RefinementRelativeDecrease" command="SetRefinementRelativeDecrease" number_of_elements="1" default_values="0.01" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          The refinement stops a part once a step lowers its energy by less than this fraction of
          what it has above an isometry's (the map refiner's RelativeDecrease).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OutsideTolerance" command="SetOutsideTolerance" number_of_elements="1" default_values="1e+299" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          How far outside its partner part an interior point may fall, relative to the diagonal of
          the part's planar bounding box, before the job fails (the correspondence extractor's
          OutsideTolerance). The default, VTK_DOUBLE_MAX (1e+299), turns the check off: the stages
          before align every part, so a point outside its partner can only come from a fold they
          reported, and its closest triangle is the best image there is. Set a small value (the
          extractor's own default is 0.01) to make such folds fail the job instead.
        </Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Cut">
        <Property name="GeodesicMethod"/>
        <Property name="FillHoles"/>
        <Property name="AutomaticSlits"/>
        <Property name="AllowNonDiskParts"/>
        <Property name="Snap"/>
      </PropertyGroup>
      <PropertyGroup label="Flatten">
        <Property name="MaximumIterations"/>
        <Property name="MinimumAngle"/>
        <Property name="MaximumAngle"/>
      </PropertyGroup>
      <PropertyGroup label="Align">
        <Property name="Reference"/>
        <Property name="MaximumSteps"/>
      </PropertyGroup>
      <PropertyGroup label="Refine">
        <Property name="Refine"/>
        <Property name="RefinementMaximumIterations"/>
        <Property name="RefinementRelativeDecrease"/>
      </PropertyGroup>
      <PropertyGroup label="Correspondence">
        <Property name="OutsideTolerance"/>
      </PropertyGroup>
      <OutputPort name="source_to_target" index="0"/>
      <OutputPort name="target_to_source" index="1"/>
      <Hints>
        <ShowInMenu category="Dense Correspondence"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
