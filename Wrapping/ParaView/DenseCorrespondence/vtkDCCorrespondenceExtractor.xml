<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="DenseCorrCorrespondenceExtractor" class="vtkDCCorrespondenceExtractor" label="DC Correspondence Extractor">
      <Documentation short_help="Maps every point of the source onto the target and back, on the input meshes."
                     long_help="Stage 5 of densecorr: each point of each aligned part is located in its partner part, both ways, and the result is expressed on the input meshes (source_to_target, target_to_source).">
        Takes the aligned source and target: meshes cut into parts by the path cutter, flattened
        by the ABF flattener and aligned pair by pair, so that partner parts share one plane
        frame. Parts are paired by the landmarks they contain. Each interior point of a part is
        located in its partner's planar triangulation (the closest triangle when it falls
        outside by round-off), except interior landmarks, which map onto their partners; each
        boundary point keeps its arc between two landmarks and its
        ratio of 3-D arc length, so that the map is continuous across the cuts. The first output
        (source_to_target) is the source input mesh, points in input order, with the point
        arrays TargetCellId (a triangle of the target input mesh), TargetBarycentric (weights of
        its corners in cell order) and TargetPoint (the image on the target surface); the second
        output (target_to_source) is the target input mesh with SourceCellId, SourceBarycentric
        and SourcePoint. An input point no triangle uses gets cell id -1 and zero weights and
        point. Field data on each output: LocatedPointCount, LandmarkPointCount,
        ClosestPointCount, BoundaryPointCount and MaxOutsideDistance (relative to the partner
        part's size).
      </Documentation>
      <InputProperty name="Source" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          The aligned source: a segmented mesh (path cutter) flattened part by part (ABF
          flattener) and aligned to the target, with the arrays PartId, InputCellId, Position3D,
          InputBarycentric, LandmarkId, LandmarkNames, InputTriangles and InputPointCount.
        </Documentation>
      </InputProperty>
      <InputProperty name="Target" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          The aligned target, made like the source from the same landmark file.
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty name="OutsideTolerance" command="SetOutsideTolerance" number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          How far outside its partner part an interior point may fall, relative to the diagonal
          of the part's planar bounding box, before the filter fails because the parts are not
          aligned. Points within it are mapped through the closest triangle.
        </Documentation>
      </DoubleVectorProperty>
      <OutputPort name="source_to_target" index="0"/>
      <OutputPort name="target_to_source" index="1"/>
      <Hints>
        <ShowInMenu category="Dense Correspondence"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
